test: brazilian
config: <calibration>
sigma_t: 11715361.67  # Pa, 2F/(pi D t)
first_breaks_radius: 0.1131662698  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.85  # share within R/2; uniform = 0.25
peak_force: 23003.05885  # N
peak_strain: 0.006760357733
particles: 1204
bonds: 6738
slit_bonds: 4682
coordination_number: 3.415282392
broken_bonds: {tensile: 334, shear: 24}
steps: 33916
dt: 1.919273594e-07  # s
dt_critical: 2.132526216e-07  # s
wall_seconds: 9.257823617
setup_seconds: 0.636139067
particle_steps_per_second: 4410849.211
neighbour_rebuilds: 69
stop_reason: post_peak
energy: {boundary_work: 10.6354786, initial: 2.863908267e-29, kinetic: 0.03382064241, bonds: 0.7820199303, contacts: 2.896059921, damping: 2.15127069, friction: 4.269729484, broken_bonds: 0.4922620882, balance_error: -0.0009699461976}  # J; balance_error: (sum - work) / work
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
  residual_stress: 45925839.94  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.631320035
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1011_brazilian_curve.csv
  curve_png: seed1011_brazilian_curve.png
  breaks_csv: seed1011_brazilian_breaks.csv
  breaks_png: seed1011_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:25:11Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
