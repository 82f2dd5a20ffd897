test: brazilian
config: <calibration>
sigma_t: 6818884.467  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.7048383522  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.568  # share within R/2; uniform = 0.25
peak_force: 13942.57526  # N
peak_strain: 0.003467402954
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 429, shear: 12}
steps: 12541
dt: 3.291977179e-07  # s
dt_critical: 3.657752422e-07  # s
wall_seconds: 2.442235894
setup_seconds: 0.00354843
particle_steps_per_second: 6182598.51
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 1.265850747, initial: 0, kinetic: 0.005588146393, bonds: 0.4583432312, contacts: 0.1227591203, damping: 0.4633726877, friction: 0.08519013089, broken_bonds: 0.1316264564, balance_error: 0.0008129120997}  # J; balance_error: (sum - work) / work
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
  residual_stress: 89115594.46  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.901408451  # neighbours per sphere within 0.1 x their mean radius, over the 142 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6557890826  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:11Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
