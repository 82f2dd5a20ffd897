test: brazilian
config: <calibration>
sigma_t: 11869700.68  # Pa, 2F/(pi D t)
first_breaks_radius: 0.113148291  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8421052632  # share within R/2; uniform = 0.25
peak_force: 23306.10278  # N
peak_strain: 0.006838492231
particles: 1204
bonds: 6738
slit_bonds: 4682
coordination_number: 3.415282392
broken_bonds: {tensile: 224, shear: 20}
steps: 52789
dt: 1.92221735e-07  # s
dt_critical: 2.135797056e-07  # s
wall_seconds: 9.865473881
setup_seconds: 0.004696893
particle_steps_per_second: 6442463.562
neighbour_rebuilds: 66
stop_reason: post_peak
energy: {boundary_work: 8.06661921, initial: 2.868695493e-29, kinetic: 0.001250766273, bonds: 0.6610578256, contacts: 2.763298567, damping: 1.420300931, friction: 2.903638053, broken_bonds: 0.3727776719, balance_error: 0.006905570061}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1011
  porosity: 0.3892488541
  mean_overlap: 0.008639733177
  max_overlap: 0.05257199656
  residual_stress: 46002608.23  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1011_brazilian_curve.csv
  curve_png: seed1011_brazilian_curve.png
  breaks_csv: seed1011_brazilian_breaks.csv
  breaks_png: seed1011_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:38:15Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
