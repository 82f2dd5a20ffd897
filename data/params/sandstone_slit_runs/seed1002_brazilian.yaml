test: brazilian
config: <calibration>
sigma_t: 13735159.38  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3131171779  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8333333333  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6617647059  # share within R/2; uniform = 0.25
peak_force: 26968.92237  # N
peak_strain: 0.007515096909
particles: 1204
bonds: 6796
slit_bonds: 4713
coordination_number: 3.46013289
broken_bonds: {tensile: 245, shear: 11}
steps: 22526
dt: 1.858858446e-07  # s
dt_critical: 2.065398273e-07  # s
wall_seconds: 5.642930986
setup_seconds: 0.00449263
particle_steps_per_second: 4806244.143
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 7.622781092, initial: 0, kinetic: 0.01414397869, bonds: 0.9803318006, contacts: 2.510177246, damping: 1.256710886, friction: 2.508479584, broken_bonds: 0.3438762827, balance_error: -0.001188714964}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3819420795
  mean_overlap: 0.01375776405
  max_overlap: 0.06039988495
  residual_stress: 76270976.64  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:26:44Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
