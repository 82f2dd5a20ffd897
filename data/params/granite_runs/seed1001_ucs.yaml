test: ucs
config: <calibration>
E: 5.15333297e+10  # Pa, gauge strain
nu: 0.2531218339
sigma_c: 70249732.36  # Pa
E_platen: 4.545355895e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 13}
peak_force: 137935.0269  # N
peak_strain: 0.002381802059
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 4467, shear: 0}
steps: 24481
dt: 1.978522577e-07  # s
dt_critical: 2.198358419e-07  # s
wall_seconds: 12.41476617
setup_seconds: 0.010274309
particle_steps_per_second: 9520458.652
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 22.204768, initial: 0, kinetic: 0.05513962811, bonds: 9.838489578, contacts: 0.5686336667, damping: 9.020257759, friction: 0.3711385878, broken_bonds: 2.359862492, balance_error: 0.000394226557}  # J; balance_error: (sum - work) / work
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
  residual_stress: 87185564.26  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.887895051  # neighbours per sphere within 0.1 x their mean radius, over the 1677 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4360543006  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:11:57Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
