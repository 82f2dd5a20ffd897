test: brazilian
config: <calibration>
sigma_t: 11793492.43  # Pa, 2F/(pi D t)
first_breaks_radius: 0.1131542219  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8571428571  # share within R/2; uniform = 0.25
peak_force: 23156.46823  # N
peak_strain: 0.006798663285
particles: 1204
bonds: 6738
slit_bonds: 4682
coordination_number: 3.415282392
broken_bonds: {tensile: 325, shear: 22}
steps: 31081
dt: 1.921713767e-07  # s
dt_critical: 2.135237519e-07  # s
wall_seconds: 7.59664138
setup_seconds: 0.004013516
particle_steps_per_second: 4926061.68
neighbour_rebuilds: 100
stop_reason: post_peak
energy: {boundary_work: 9.865693951, initial: 2.867512797e-29, kinetic: 0.006062490898, bonds: 0.8288578689, contacts: 2.904143182, damping: 1.918168722, friction: 3.729704905, broken_bonds: 0.4673793549, balance_error: -0.001153231373}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1011
  porosity: 0.3892488541
  mean_overlap: 0.008639733177
  max_overlap: 0.05257199656
  residual_stress: 45983642.44  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1011_brazilian_curve.csv
  curve_png: seed1011_brazilian_curve.png
  breaks_csv: seed1011_brazilian_breaks.csv
  breaks_png: seed1011_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:36:12Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
