test: brazilian
config: <calibration>
sigma_t: 10114328.92  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3753057494  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6153846154  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4393939394  # share within R/2; uniform = 0.25
peak_force: 19859.4384  # N
peak_strain: 0.00974797785
particles: 1204
bonds: 6743
slit_bonds: 4749
coordination_number: 3.312292359
broken_bonds: {tensile: 253, shear: 7}
steps: 29931
dt: 1.894451907e-07  # s
dt_critical: 2.104946563e-07  # s
wall_seconds: 6.605372714
setup_seconds: 0.63816451
particle_steps_per_second: 5455698.802
neighbour_rebuilds: 10
stop_reason: post_peak
energy: {boundary_work: 7.686963375, initial: 3.175570462e-30, kinetic: 0.009161269894, bonds: 0.7176302609, contacts: 1.959792594, damping: 1.47576419, friction: 3.210643512, broken_bonds: 0.3041715455, balance_error: -0.001274886184}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3847885768
  mean_overlap: 0.01101227702
  max_overlap: 0.0524507525
  residual_stress: 58763360.33  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.635388734
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.595162864  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:32:22Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
