test: brazilian
config: <calibration>
sigma_t: 7404543.931  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7859444166  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.3805309735  # share within R/2; uniform = 0.25
peak_force: 14538.78801  # N
peak_strain: 0.003117856249
particles: 1204
bonds: 4152
coordination_number: 6.897009967
broken_bonds: {tensile: 262, shear: 55}
steps: 13201
dt: 1.96005451e-07  # s
dt_critical: 2.177838344e-07  # s
wall_seconds: 1.655854435
setup_seconds: 0.002083891
particle_steps_per_second: 9598672.241
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.068334285, initial: 0, kinetic: 0.006308550023, bonds: 0.3992156514, contacts: 0.1349150668, damping: 0.334999373, friction: 0.06311677175, broken_bonds: 0.1300366908, balance_error: 0.0002413277645}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3938474872
  mean_overlap: 0.006849583576
  max_overlap: 0.03303617497
  residual_stress: 92742072.59  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7722821669  # 1/s
files:
  curve_csv: seed1006_brazilian_curve.csv
  curve_png: seed1006_brazilian_curve.png
  breaks_csv: seed1006_brazilian_breaks.csv
  breaks_png: seed1006_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:16:16Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
