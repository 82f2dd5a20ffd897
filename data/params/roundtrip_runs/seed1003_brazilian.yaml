test: brazilian
config: <calibration>
sigma_t: 6862263.806  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.6960538349  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.0625  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5903614458  # share within R/2; uniform = 0.25
peak_force: 14031.273  # N
peak_strain: 0.003529448138
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 450, shear: 0}
steps: 12001
dt: 3.289076752e-07  # s
dt_critical: 3.654529725e-07  # s
wall_seconds: 1.563516057
setup_seconds: 0.003237342
particle_steps_per_second: 9241481.042
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.096909911, initial: 0, kinetic: 0.001973649221, bonds: 0.5038786045, contacts: 0.1294129736, damping: 0.347134561, friction: 0.008350165183, broken_bonds: 0.1072221821, balance_error: 0.0009683790543}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 88990994.62  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.901408451  # neighbours per sphere within 0.1 x their mean radius, over the 142 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6308847292  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:50:58Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
