test: brazilian
config: <calibration>
sigma_t: 15585946.83  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.6838160166  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.1904761905  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6301369863  # share within R/2; uniform = 0.25
peak_force: 31868.59047  # N
peak_strain: 0.006683589363
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 473, shear: 0}
steps: 11431
dt: 3.306486402e-07  # s
dt_critical: 3.67387378e-07  # s
wall_seconds: 1.467769559
setup_seconds: 0.002627973
particle_steps_per_second: 9376760.756
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 6.537433971, initial: 0, kinetic: 0.0103048316, bonds: 2.90763117, contacts: 0.5645003518, damping: 2.241693757, friction: 0.06167522028, broken_bonds: 0.7560514409, balance_error: 0.0006765345578}  # J; balance_error: (sum - work) / work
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
  residual_stress: 213562360.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.089041096  # neighbours per sphere within 0.1 x their mean radius, over the 146 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 1.661538186  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 2497382-dirty
  date: 2026-12-25T10:20:27Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
