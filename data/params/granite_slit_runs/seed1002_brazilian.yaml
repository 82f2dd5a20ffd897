test: brazilian
config: <calibration>
sigma_t: 11601478.72  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3720455389  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5740740741  # share within R/2; uniform = 0.25
peak_force: 22779.45019  # N
peak_strain: 0.003701945359
particles: 1204
bonds: 6796
slit_bonds: 5430
coordination_number: 2.26910299
broken_bonds: {tensile: 163, shear: 1}
steps: 31465
dt: 1.073032161e-07  # s
dt_critical: 1.192257956e-07  # s
wall_seconds: 8.519584584
setup_seconds: 0.004811838
particle_steps_per_second: 4446679.251
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 3.280300834, initial: 0, kinetic: 0.001077219603, bonds: 0.2547886406, contacts: 1.031174958, damping: 0.6017052902, friction: 1.309599962, broken_bonds: 0.07910268512, balance_error: -0.0008694566881}  # J; balance_error: (sum - work) / work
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
  residual_stress: 203896879.9  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:11:45Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
