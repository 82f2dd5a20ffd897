test: brazilian
config: <calibration>
sigma_t: 15340561.9  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3674508466  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.9  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5327102804  # share within R/2; uniform = 0.25
peak_force: 30121.12286  # N
peak_strain: 0.005587418409
particles: 1204
bonds: 6738
slit_bonds: 5359
coordination_number: 2.290697674
broken_bonds: {tensile: 198, shear: 7}
steps: 39445
dt: 1.07102372e-07  # s
dt_critical: 1.190026356e-07  # s
wall_seconds: 9.744799872
setup_seconds: 0.005570724
particle_steps_per_second: 4873551.086
neighbour_rebuilds: 17
stop_reason: post_peak
energy: {boundary_work: 4.978126564, initial: 2.768200157e-29, kinetic: 0.008178208141, bonds: 0.2996832411, contacts: 1.688459936, damping: 0.6995727384, friction: 2.14901992, broken_bonds: 0.128440737, balance_error: -0.0009585499587}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 89370610.67  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:14:19Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
