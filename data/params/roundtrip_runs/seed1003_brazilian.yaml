test: brazilian
config: <calibration>
sigma_t: 7247159.965  # Pa, 2F/(pi D t)
first_breaks_radius: 0.812010766  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.07142857143  # share within R/2; uniform = 0.25
peak_force: 14229.76532  # N
peak_strain: 0.003745972655
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 283, shear: 123}
steps: 15302
dt: 2.027472038e-07  # s
dt_critical: 2.252746709e-07  # s
wall_seconds: 2.006596732
setup_seconds: 0.002859133
particle_steps_per_second: 9181519.987
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.542564653, initial: 0, kinetic: 0.005211832274, bonds: 0.3888363734, contacts: 0.235216454, damping: 0.477221403, friction: 0.2339739189, broken_bonds: 0.202849881, balance_error: 0.0004830978184}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 89493570.87  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8613555037  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: a650db6
  date: 2026-12-15T06:44:52Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
