test: brazilian
config: <calibration>
sigma_t: 12350901.38  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3297418184  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8333333333  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4296875  # share within R/2; uniform = 0.25
peak_force: 24250.93815  # N
peak_strain: 0.00970147979
particles: 1204
bonds: 6753
slit_bonds: 4789
coordination_number: 3.262458472
broken_bonds: {tensile: 212, shear: 18}
steps: 55445
dt: 1.937210285e-07  # s
dt_critical: 2.152455873e-07  # s
wall_seconds: 11.97278271
setup_seconds: 0.00387208
particle_steps_per_second: 5575627.788
neighbour_rebuilds: 50
stop_reason: post_peak
energy: {boundary_work: 8.854466207, initial: 1.35466176e-29, kinetic: 0.006216256897, bonds: 0.6735660482, contacts: 2.725541453, damping: 1.569728017, friction: 3.511594645, broken_bonds: 0.3557958226, balance_error: -0.001357954862}  # J; balance_error: (sum - work) / work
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
  residual_stress: 50606286.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:26:44Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
