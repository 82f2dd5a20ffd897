test: brazilian
config: <calibration>
sigma_t: 7133334.422  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7232323961  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.1791044776  # share within R/2; uniform = 0.25
peak_force: 14006.26939  # N
peak_strain: 0.003455864303
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 263, shear: 73}
steps: 16321
dt: 2.030025972e-07  # s
dt_critical: 2.255584414e-07  # s
wall_seconds: 1.973583069
setup_seconds: 0.002307455
particle_steps_per_second: 9956755.461
neighbour_rebuilds: 6
stop_reason: post_peak
energy: {boundary_work: 1.305066596, initial: 0, kinetic: 0.00511742977, bonds: 0.3723803555, contacts: 0.1902439778, damping: 0.4372972909, friction: 0.15531626, broken_bonds: 0.1451648971, balance_error: 0.0003475802852}  # J; balance_error: (sum - work) / work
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
  residual_stress: 89268532.42  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7723666414  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:16Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
