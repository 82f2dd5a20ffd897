test: brazilian
config: <calibration>
sigma_t: 13640058.79  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3131208793  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8333333333  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6617647059  # share within R/2; uniform = 0.25
peak_force: 26782.1928  # N
peak_strain: 0.007476930334
particles: 1204
bonds: 6796
slit_bonds: 4713
coordination_number: 3.46013289
broken_bonds: {tensile: 240, shear: 14}
steps: 22791
dt: 1.856498086e-07  # s
dt_critical: 2.062775651e-07  # s
wall_seconds: 6.211477903
setup_seconds: 0.004498832
particle_steps_per_second: 4417686.81
neighbour_rebuilds: 24
stop_reason: post_peak
energy: {boundary_work: 7.49343137, initial: 0, kinetic: 0.004338953728, bonds: 0.9336775538, contacts: 2.630128182, damping: 1.298773155, friction: 2.278049323, broken_bonds: 0.3423532704, balance_error: -0.0008155050324}  # J; balance_error: (sum - work) / work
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
  residual_stress: 76175102.27  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:14:31Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
