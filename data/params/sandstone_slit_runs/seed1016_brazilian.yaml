test: brazilian
config: <calibration>
sigma_t: 12572421.53  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2213664584  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.9285714286  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5302013423  # share within R/2; uniform = 0.25
peak_force: 24685.89194  # N
peak_strain: 0.009548178185
particles: 1204
bonds: 6760
slit_bonds: 4780
coordination_number: 3.289036545
broken_bonds: {tensile: 255, shear: 15}
steps: 50205
dt: 1.910786028e-07  # s
dt_critical: 2.123095587e-07  # s
wall_seconds: 9.480478718
setup_seconds: 0.004158798
particle_steps_per_second: 6375924.866
neighbour_rebuilds: 27
stop_reason: post_peak
energy: {boundary_work: 7.892561996, initial: 7.171738732e-30, kinetic: 0.003547471406, bonds: 0.8466691777, contacts: 2.621013002, damping: 1.318470142, friction: 2.722504363, broken_bonds: 0.3774875275, balance_error: -0.0003636732173}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1016
  porosity: 0.385873254
  mean_overlap: 0.01098337502
  max_overlap: 0.05204041823
  residual_stress: 58926727.19  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1016_brazilian_curve.csv
  curve_png: seed1016_brazilian_curve.png
  breaks_csv: seed1016_brazilian_breaks.csv
  breaks_png: seed1016_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:43:10Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
