test: brazilian
config: <calibration>
sigma_t: 12863330.28  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3065159353  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8571428571  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5238095238  # share within R/2; uniform = 0.25
peak_force: 25257.08994  # N
peak_strain: 0.009858878923
particles: 1204
bonds: 6740
slit_bonds: 4765
coordination_number: 3.280730897
broken_bonds: {tensile: 199, shear: 18}
steps: 27385
dt: 1.866990295e-07  # s
dt_critical: 2.074433662e-07  # s
wall_seconds: 6.69767316
setup_seconds: 0.003816671
particle_steps_per_second: 4922835.022
neighbour_rebuilds: 13
stop_reason: post_peak
energy: {boundary_work: 8.01402235, initial: 0, kinetic: 0.01024783824, bonds: 0.8051953211, contacts: 2.728913516, damping: 1.433079392, friction: 2.717841872, broken_bonds: 0.3090894456, balance_error: -0.001204759072}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1009
  porosity: 0.3908067964
  mean_overlap: 0.007996410144
  max_overlap: 0.04653473858
  residual_stress: 41996929.16  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1009_brazilian_curve.csv
  curve_png: seed1009_brazilian_curve.png
  breaks_csv: seed1009_brazilian_breaks.csv
  breaks_png: seed1009_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:34:22Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
