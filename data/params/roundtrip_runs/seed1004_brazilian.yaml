test: brazilian
config: <calibration>
sigma_t: 5945188.087  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8853381162  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.1470588235  # share within R/2; uniform = 0.25
peak_force: 11673.34952  # N
peak_strain: 0.003303450711
particles: 1204
bonds: 4198
coordination_number: 6.973421927
broken_bonds: {tensile: 123, shear: 41}
steps: 19201
dt: 2.029768872e-07  # s
dt_critical: 2.255298747e-07  # s
wall_seconds: 2.381168639
setup_seconds: 0.002280255
particle_steps_per_second: 9708679.856
neighbour_rebuilds: 11
stop_reason: post_peak
energy: {boundary_work: 0.9899969514, initial: 7.657029264e-29, kinetic: 0.0009509761528, bonds: 0.2679831761, contacts: 0.1423526361, damping: 0.3493729489, friction: 0.1539794982, broken_bonds: 0.07543828976, balance_error: 8.138800119e-05}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3909324504
  mean_overlap: 0.008926129616
  max_overlap: 0.04702194965
  residual_stress: 127395817.6  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7723666414  # 1/s
files:
  curve_csv: seed1004_brazilian_curve.csv
  curve_png: seed1004_brazilian_curve.png
  breaks_csv: seed1004_brazilian_breaks.csv
  breaks_png: seed1004_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:22Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
