test: brazilian
config: <calibration>
sigma_t: 4905001.558  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8081796284  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0  # share within R/2; uniform = 0.25
peak_force: 9630.948041  # N
peak_strain: 0.003737979174
particles: 1204
bonds: 4228
coordination_number: 7.023255814
broken_bonds: {tensile: 111, shear: 58}
steps: 20626
dt: 1.929849877e-07  # s
dt_critical: 2.144277641e-07  # s
wall_seconds: 2.487162874
setup_seconds: 0.00237854
particle_steps_per_second: 9984751.807
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 0.9453670151, initial: 0, kinetic: 0.001934011673, bonds: 0.1846079881, contacts: 0.1381393741, damping: 0.342965988, friction: 0.1884569728, broken_bonds: 0.08911495096, balance_error: -0.0001562669383}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3847885768
  mean_overlap: 0.01101227702
  max_overlap: 0.0524507525
  residual_stress: 157435499.5  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7723666414  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:28Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
