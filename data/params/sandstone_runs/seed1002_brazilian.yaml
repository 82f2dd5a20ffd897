test: brazilian
config: <calibration>
sigma_t: 15563073.23  # Pa, 2F/(pi D t)
first_breaks_radius: 0.6838793305  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.1904761905  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6186046512  # share within R/2; uniform = 0.25
peak_force: 30558.02282  # N
peak_strain: 0.006423981777
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 466, shear: 0}
steps: 11377
dt: 3.30741719e-07  # s
dt_critical: 3.674907988e-07  # s
wall_seconds: 1.486559904
setup_seconds: 0.596136417
particle_steps_per_second: 9214501.187
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 5.947620438, initial: 0, kinetic: 0.003760155428, bonds: 2.730124937, contacts: 0.5214821294, damping: 2.006954636, friction: 0.02540895409, broken_bonds: 0.6652150397, balance_error: 0.0008953857194}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3819420795
  mean_overlap: 0.01375776405
  max_overlap: 0.06039988495
  residual_stress: 213442174.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.591041634
  from_cache: false
  bulk_coordination: 8.089041096  # neighbours per sphere within 0.1 x their mean radius, over the 146 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 1.593020857  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:35:55Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
