test: brazilian
config: <calibration>
sigma_t: 4908788.164  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8081798758  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0  # share within R/2; uniform = 0.25
peak_force: 9638.383025  # N
peak_strain: 0.003736811217
particles: 1204
bonds: 4228
coordination_number: 7.023255814
broken_bonds: {tensile: 107, shear: 50}
steps: 19636
dt: 1.929457908e-07  # s
dt_critical: 2.14384212e-07  # s
wall_seconds: 2.440959724
setup_seconds: 0.002062891
particle_steps_per_second: 9685429.779
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 0.8896187979, initial: 0, kinetic: 0.003244267417, bonds: 0.1856603377, contacts: 0.1275064283, damping: 0.3266424965, friction: 0.1667416718, broken_bonds: 0.07974258617, balance_error: -9.106148444e-05}  # J; balance_error: (sum - work) / work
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
  residual_stress: 157499471.8  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7722821669  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:16:11Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
