test: brazilian
config: <calibration>
sigma_t: 11886430.5  # Pa, 2F/(pi D t)
first_breaks_radius: 0.28409101  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6571428571  # share within R/2; uniform = 0.25
peak_force: 23338.95172  # N
peak_strain: 0.00367704837
particles: 1204
bonds: 6785
slit_bonds: 5454
coordination_number: 2.210963455
broken_bonds: {tensile: 87, shear: 0}
steps: 18388
dt: 1.077764675e-07  # s
dt_critical: 1.197516305e-07  # s
wall_seconds: 4.764057583
setup_seconds: 0.651565218
particle_steps_per_second: 4647120.992
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.879437035, initial: 0, kinetic: 0.0009137152284, bonds: 0.1504674467, contacts: 0.8545157954, damping: 0.2457716469, friction: 0.5884685658, broken_bonds: 0.03734732187, balance_error: -0.001038897944}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.388578342
  mean_overlap: 0.009575515293
  max_overlap: 0.0467618772
  residual_stress: 134084516.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.647406793
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:20:26Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
