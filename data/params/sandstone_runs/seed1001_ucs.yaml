test: ucs
config: <calibration>
E: 1.920700226e+10  # Pa, gauge strain
nu: 0.2323042857
sigma_c: 84103965.24  # Pa
E_platen: 1.797501781e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 22}
peak_force: 165137.7496  # N
peak_strain: 0.005995033422
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 4300, shear: 0}
steps: 20257
dt: 3.225163533e-07  # s
dt_critical: 3.583515037e-07  # s
wall_seconds: 10.76289665
setup_seconds: 0.017241324
particle_steps_per_second: 9086847.078
neighbour_rebuilds: 37
stop_reason: post_peak
energy: {boundary_work: 72.99763499, initial: 0, kinetic: 0.09673131531, bonds: 33.66535958, contacts: 2.216264895, damping: 28.81187003, friction: 0.9566047969, broken_bonds: 7.29296361, balance_error: 0.0005775424847}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3875792517
  mean_overlap: 0.002107733774
  max_overlap: 0.01260227749
  residual_stress: 29821979.66  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.887895051  # neighbours per sphere within 0.1 x their mean radius, over the 1677 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8256253386  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:46:00Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
