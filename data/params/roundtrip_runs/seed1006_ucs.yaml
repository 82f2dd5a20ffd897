test: ucs
config: <calibration>
E: 1.965637538e+10  # Pa, gauge strain
nu: 0.2073262405
sigma_c: 35839850.45  # Pa
E_platen: 1.834977822e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 10}
peak_force: 70371.38182  # N
peak_strain: 0.002381247937
particles: 4828
bonds: 17160
coordination_number: 7.108533554
broken_bonds: {tensile: 3007, shear: 100}
steps: 17375
dt: 3.17862764e-07  # s
dt_critical: 3.531808489e-07  # s
wall_seconds: 12.85756919
setup_seconds: 0.018959217
particle_steps_per_second: 6524289.213
neighbour_rebuilds: 24
stop_reason: post_peak
energy: {boundary_work: 9.79178795, initial: 0, kinetic: 0.02082363609, bonds: 4.030567729, contacts: 0.3416202443, damping: 3.775797838, friction: 0.6650189453, broken_bonds: 0.9611439518, balance_error: 0.0003252107078}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3896777258
  mean_overlap: 0.0009940607708
  max_overlap: 0.005086073735
  residual_stress: 12596766.07  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.835427887  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3278945413  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:28Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
