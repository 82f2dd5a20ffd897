test: brazilian
config: <calibration>
sigma_t: 6985057.5  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7872784022  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4  # share within R/2; uniform = 0.25
peak_force: 13715.12833  # N
peak_strain: 0.003346850614
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 268, shear: 53}
steps: 17761
dt: 1.98948513e-07  # s
dt_critical: 2.210539033e-07  # s
wall_seconds: 2.201088514
setup_seconds: 0.005473909
particle_steps_per_second: 9715303.98
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.116509049, initial: 1.106015338e-28, kinetic: 0.001232725256, bonds: 0.368696674, contacts: 0.1714609034, damping: 0.3302600601, friction: 0.1170600733, broken_bonds: 0.128133964, balance_error: 0.0003003565915}  # J; balance_error: (sum - work) / work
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
  residual_stress: 203663990.9  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7723666414  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:06Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
