test: brazilian
config: <calibration>
sigma_t: 14642312.37  # Pa, 2F/(pi D t)
first_breaks_radius: 0.4520268486  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.5714285714  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4615384615  # share within R/2; uniform = 0.25
peak_force: 28750.1131  # N
peak_strain: 0.005043169696
particles: 1204
bonds: 6752
slit_bonds: 5440
coordination_number: 2.179401993
broken_bonds: {tensile: 154, shear: 8}
steps: 37409
dt: 1.090911172e-07  # s
dt_critical: 1.212123524e-07  # s
wall_seconds: 11.8567065
setup_seconds: 0.657525402
particle_steps_per_second: 3798730.787
neighbour_rebuilds: 6
stop_reason: post_peak
energy: {boundary_work: 4.302116695, initial: 3.407015577e-29, kinetic: 0.006610899622, bonds: 0.2771160195, contacts: 1.446214934, damping: 0.8145679674, friction: 1.827066282, broken_bonds: 0.1046463823, balance_error: 0.04046979722}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1010
  porosity: 0.3948043094
  mean_overlap: 0.006333241347
  max_overlap: 0.03118204954
  residual_stress: 86566305.44  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.652647719
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1010_brazilian_curve.csv
  curve_png: seed1010_brazilian_curve.png
  breaks_csv: seed1010_brazilian_breaks.csv
  breaks_png: seed1010_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:23:49Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
