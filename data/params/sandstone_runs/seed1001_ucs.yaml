test: ucs
config: <calibration>
E: 1.919433146e+10  # Pa, gauge strain
nu: 0.2322104721
sigma_c: 80570662.98  # Pa
E_platen: 1.794645747e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 21}
peak_force: 158200.1268  # N
peak_strain: 0.005769516437
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 4189, shear: 0}
steps: 20257
dt: 3.233636748e-07  # s
dt_critical: 3.59292972e-07  # s
wall_seconds: 10.8726618
setup_seconds: 2.037390266
particle_steps_per_second: 8995110.657
neighbour_rebuilds: 29
stop_reason: post_peak
energy: {boundary_work: 67.93728935, initial: 0, kinetic: 0.08399135815, bonds: 32.01487644, contacts: 2.144040837, damping: 26.10498294, friction: 0.9977948973, broken_bonds: 6.62973645, balance_error: 0.0005613055067}  # J; balance_error: (sum - work) / work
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
  residual_stress: 29803201.49  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.025869499
  from_cache: false
  bulk_coordination: 7.887895051  # neighbours per sphere within 0.1 x their mean radius, over the 1677 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7965104285  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:35:54Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
