test: brazilian
config: <calibration>
sigma_t: 9685225.4  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3826100772  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8076923077  # share within R/2; uniform = 0.25
peak_force: 19016.8956  # N
peak_strain: 0.006792904471
particles: 1204
bonds: 6743
slit_bonds: 4700
coordination_number: 3.393687708
broken_bonds: {tensile: 221, shear: 8}
steps: 49336
dt: 1.888944886e-07  # s
dt_critical: 2.098827651e-07  # s
wall_seconds: 9.197110173
setup_seconds: 0.007047865
particle_steps_per_second: 6458609.594
neighbour_rebuilds: 13
stop_reason: post_peak
energy: {boundary_work: 5.721403003, initial: 3.187439436e-30, kinetic: 0.001034775079, bonds: 0.7149147935, contacts: 1.714126028, damping: 0.936024231, friction: 2.070082482, broken_bonds: 0.2871217168, balance_error: 0.000332265229}  # J; balance_error: (sum - work) / work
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
  residual_stress: 58982993.57  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:31:25Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
