test: brazilian
config: <calibration>
sigma_t: 6230266.219  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.723590514  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.2272727273  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4473684211  # share within R/2; uniform = 0.25
peak_force: 12739.02734  # N
peak_strain: 0.003928014665
particles: 1204
bonds: 4198
coordination_number: 6.973421927
broken_bonds: {tensile: 463, shear: 9}
steps: 15796
dt: 3.339110884e-07  # s
dt_critical: 3.710123205e-07  # s
wall_seconds: 2.951380578
setup_seconds: 0.003277128
particle_steps_per_second: 6443894.136
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 1.208877079, initial: 7.643910975e-29, kinetic: 0.001707263155, bonds: 0.4824005077, contacts: 0.127784661, damping: 0.4149789569, friction: 0.04986033844, broken_bonds: 0.1331435019, balance_error: 0.0008256837286}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3909324504
  mean_overlap: 0.008926129616
  max_overlap: 0.04702194965
  residual_stress: 127177558.6  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.177777778  # neighbours per sphere within 0.1 x their mean radius, over the 135 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6557890826  # 1/s
files:
  curve_csv: seed1004_brazilian_curve.csv
  curve_png: seed1004_brazilian_curve.png
  breaks_csv: seed1004_brazilian_breaks.csv
  breaks_png: seed1004_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:15Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
