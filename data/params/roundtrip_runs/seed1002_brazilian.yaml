test: brazilian
config: <calibration>
sigma_t: 6409068.303  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.7662600605  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6477987421  # share within R/2; uniform = 0.25
peak_force: 13104.62401  # N
peak_strain: 0.003166985191
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 447, shear: 0}
steps: 13105
dt: 3.344929634e-07  # s
dt_critical: 3.716588482e-07  # s
wall_seconds: 2.527695209
setup_seconds: 0.003234186
particle_steps_per_second: 6242216.207
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.069950083, initial: 1.102576713e-28, kinetic: 0.0009842648606, bonds: 0.4626952433, contacts: 0.1248864946, damping: 0.3643234504, friction: 0.007600522439, broken_bonds: 0.1103676261, balance_error: 0.0008481875192}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3819420795
  mean_overlap: 0.01375776405
  max_overlap: 0.06039988495
  residual_stress: 203030795.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.089041096  # neighbours per sphere within 0.1 x their mean radius, over the 146 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6308847292  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:50:44Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
