test: brazilian
config: <calibration>
sigma_t: 15671449.67  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.6838398804  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.1666666667  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6204081633  # share within R/2; uniform = 0.25
peak_force: 32043.41816  # N
peak_strain: 0.006833294847
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 508, shear: 0}
steps: 12151
dt: 3.306375726e-07  # s
dt_critical: 3.673750806e-07  # s
wall_seconds: 1.584658827
setup_seconds: 0.003112096
particle_steps_per_second: 9232147.482
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 7.078972143, initial: 0, kinetic: 0.02162875668, bonds: 3.052788486, contacts: 0.5636713732, damping: 2.554541629, friction: 0.06834911051, broken_bonds: 0.8235643329, balance_error: 0.0007870556095}  # J; balance_error: (sum - work) / work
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
  residual_stress: 213576658.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.089041096  # neighbours per sphere within 0.1 x their mean radius, over the 146 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 1.651250677  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:46:01Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
