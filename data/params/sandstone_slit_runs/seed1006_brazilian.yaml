test: brazilian
config: <calibration>
sigma_t: 10995504.48  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3642525638  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6785714286  # share within R/2; uniform = 0.25
peak_force: 21589.62255  # N
peak_strain: 0.005649141727
particles: 1204
bonds: 6751
slit_bonds: 4710
coordination_number: 3.390365449
broken_bonds: {tensile: 229, shear: 12}
steps: 22992
dt: 1.905230772e-07  # s
dt_critical: 2.11692308e-07  # s
wall_seconds: 5.775280073
setup_seconds: 0.628997349
particle_steps_per_second: 4793251.176
neighbour_rebuilds: 8
stop_reason: post_peak
energy: {boundary_work: 7.356842665, initial: 5.409604505e-29, kinetic: 0.002832793115, bonds: 0.6528411889, contacts: 2.228023361, damping: 1.585883634, friction: 2.700286269, broken_bonds: 0.318681538, balance_error: 0.01790253311}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3938474872
  mean_overlap: 0.006849583576
  max_overlap: 0.03303617497
  residual_stress: 34673617.83  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.625766073
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1006_brazilian_curve.csv
  curve_png: seed1006_brazilian_curve.png
  breaks_csv: seed1006_brazilian_breaks.csv
  breaks_png: seed1006_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:18:52Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
