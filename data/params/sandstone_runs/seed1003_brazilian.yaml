test: brazilian
config: <calibration>
sigma_t: 16677057.03  # Pa, 2F/(pi D t)
first_breaks_radius: 0.6607691897  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.1538461538  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5910780669  # share within R/2; uniform = 0.25
peak_force: 32745.3249  # N
peak_strain: 0.007393348572
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 491, shear: 0}
steps: 36001
dt: 1.947056812e-07  # s
dt_critical: 2.163396458e-07  # s
wall_seconds: 5.086269626
setup_seconds: 0.004335041
particle_steps_per_second: 8522002.801
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 6.905681991, initial: 2.890105924e-29, kinetic: 0.006685271132, bonds: 3.105728008, contacts: 0.5394382894, damping: 2.453910746, friction: 0.05439518489, broken_bonds: 0.7490006791, balance_error: 0.0005033808309}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 93306306.16  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8017719619  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: b8e176d
  date: 2026-12-15T02:35:35Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
