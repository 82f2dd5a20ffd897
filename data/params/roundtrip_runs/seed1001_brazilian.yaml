test: brazilian
config: <calibration>
sigma_t: 6520592.924  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8204958667  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.09016393443  # share within R/2; uniform = 0.25
peak_force: 12803.15427  # N
peak_strain: 0.003570396589
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 204, shear: 71}
steps: 17121
dt: 2.046292498e-07  # s
dt_critical: 2.273658332e-07  # s
wall_seconds: 2.136244136
setup_seconds: 0.002339005
particle_steps_per_second: 9649498.226
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 1.292211604, initial: 7.660140621e-29, kinetic: 0.000148757291, bonds: 0.3710059273, contacts: 0.2770892908, damping: 0.3592864566, friction: 0.1578051209, broken_bonds: 0.1273629916, balance_error: 0.0003768269771}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3860261053
  mean_overlap: 0.009470145473
  max_overlap: 0.04451612685
  residual_stress: 135131551.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7722821669  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:15:47Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
