test: brazilian
config: <calibration>
sigma_t: 14776415.7  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.5654443734  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.3703703704  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5808823529  # share within R/2; uniform = 0.25
peak_force: 30213.3419  # N
peak_strain: 0.007406495244
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 533, shear: 0}
steps: 11881
dt: 3.361592893e-07  # s
dt_critical: 3.735103214e-07  # s
wall_seconds: 1.537283638
setup_seconds: 0.003184543
particle_steps_per_second: 9305194.986
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 7.587025285, initial: 3.791807358e-29, kinetic: 0.01167561713, bonds: 3.062201632, contacts: 0.5340708621, damping: 2.991437737, friction: 0.08058579605, broken_bonds: 0.9152386828, balance_error: 0.001078821009}  # J; balance_error: (sum - work) / work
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
  residual_stress: 141651071.8  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.172661871  # neighbours per sphere within 0.1 x their mean radius, over the 139 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 1.651250677  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:46:02Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
