test: brazilian
config: <calibration>
sigma_t: 12435857.07  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3306919892  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8461538462  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4604316547  # share within R/2; uniform = 0.25
peak_force: 24417.74825  # N
peak_strain: 0.009800496861
particles: 1204
bonds: 6753
slit_bonds: 4789
coordination_number: 3.262458472
broken_bonds: {tensile: 224, shear: 21}
steps: 28981
dt: 1.936702774e-07  # s
dt_critical: 2.151891972e-07  # s
wall_seconds: 7.243243703
setup_seconds: 0.003074868
particle_steps_per_second: 4817333.978
neighbour_rebuilds: 41
stop_reason: post_peak
energy: {boundary_work: 9.36945415, initial: 1.354103265e-29, kinetic: 0.009300138439, bonds: 0.6705803005, contacts: 2.936738083, damping: 1.72165158, friction: 3.644950339, broken_bonds: 0.3743266136, balance_error: -0.001270842019}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3860261053
  mean_overlap: 0.009470145473
  max_overlap: 0.04451612685
  residual_stress: 50585422.92  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:26:47Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
