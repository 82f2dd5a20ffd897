test: brazilian
config: <calibration>
sigma_t: 14824696.52  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.5718676999  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.347826087  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.563559322  # share within R/2; uniform = 0.25
peak_force: 30312.06172  # N
peak_strain: 0.007127752165
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 508, shear: 0}
steps: 11476
dt: 3.367345863e-07  # s
dt_critical: 3.741495403e-07  # s
wall_seconds: 1.477116787
setup_seconds: 0.002900587
particle_steps_per_second: 9354103.969
neighbour_rebuilds: 8
stop_reason: post_peak
energy: {boundary_work: 7.393875197, initial: 3.79155352e-29, kinetic: 0.008056690881, bonds: 3.054412579, contacts: 0.5128157804, damping: 2.865883496, friction: 0.04885127721, broken_bonds: 0.9103543549, balance_error: 0.0008789681613}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3860261053
  mean_overlap: 0.009470145473
  max_overlap: 0.04451612685
  residual_stress: 141641589.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.172661871  # neighbours per sphere within 0.1 x their mean radius, over the 139 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 1.661538186  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 2497382-dirty
  date: 2026-12-25T10:20:27Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
