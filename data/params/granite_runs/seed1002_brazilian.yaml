test: brazilian
config: <calibration>
sigma_t: 13422476.19  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.7196595246  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.125  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5487804878  # share within R/2; uniform = 0.25
peak_force: 27444.94136  # N
peak_strain: 0.002944971884
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 536, shear: 0}
steps: 15391
dt: 2.03471523e-07  # s
dt_critical: 2.260794699e-07  # s
wall_seconds: 2.840906553
setup_seconds: 0.007557359
particle_steps_per_second: 6522834.755
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 2.407206457, initial: 0, kinetic: 0.001259580811, bonds: 1.028297174, contacts: 0.177032545, damping: 0.9222856218, friction: 0.008686492337, broken_bonds: 0.2715457373, balance_error: 0.000789584754}  # J; balance_error: (sum - work) / work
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
  residual_stress: 625041978.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.089041096  # neighbours per sphere within 0.1 x their mean radius, over the 146 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.9047909176  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:51:00Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
