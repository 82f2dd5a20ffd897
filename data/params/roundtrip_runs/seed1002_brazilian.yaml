test: brazilian
config: <calibration>
sigma_t: 6378984.382  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8414042065  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.1063829787  # share within R/2; uniform = 0.25
peak_force: 12525.10655  # N
peak_strain: 0.003149571136
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 225, shear: 94}
steps: 9901
dt: 3.342882513e-07  # s
dt_critical: 3.714313903e-07  # s
wall_seconds: 2.023132416
setup_seconds: 0.006924675
particle_steps_per_second: 5892250.999
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.097942782, initial: 1.103927522e-28, kinetic: 0.002613222602, bonds: 0.3278641302, contacts: 0.1662602506, damping: 0.3181283439, friction: 0.1689578828, broken_bonds: 0.114931904, balance_error: 0.000740432452}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3819420795
  mean_overlap: 0.01375776405
  max_overlap: 0.06039988495
  residual_stress: 203279536.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.089041096  # neighbours per sphere within 0.1 x their mean radius, over the 146 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8220305545  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:16:48Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
