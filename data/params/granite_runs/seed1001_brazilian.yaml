test: brazilian
config: <calibration>
sigma_t: 12896741.3  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.7166116282  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.08823529412  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5130434783  # share within R/2; uniform = 0.25
peak_force: 26369.97107  # N
peak_strain: 0.003503789483
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 562, shear: 0}
steps: 16336
dt: 2.061090518e-07  # s
dt_critical: 2.290100576e-07  # s
wall_seconds: 2.557729086
setup_seconds: 0.003040231
particle_steps_per_second: 7689846.477
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 2.78350411, initial: 1.109689977e-28, kinetic: 0.003035281109, bonds: 1.107945226, contacts: 0.2118431842, damping: 1.124742283, friction: 0.01809285889, broken_bonds: 0.3199397801, balance_error: 0.000752470038}  # J; balance_error: (sum - work) / work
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
  residual_stress: 414548419.2  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.172661871  # neighbours per sphere within 0.1 x their mean radius, over the 139 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.9047909176  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:51:01Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
