test: brazilian
config: <calibration>
sigma_t: 13387937.91  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.7069176278  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.08333333333  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5325203252  # share within R/2; uniform = 0.25
peak_force: 27374.32093  # N
peak_strain: 0.003168270383
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 511, shear: 0}
steps: 16009
dt: 1.983368481e-07  # s
dt_critical: 2.203742756e-07  # s
wall_seconds: 7.650612334
setup_seconds: 0.015207002
particle_steps_per_second: 2519384.744
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 2.445098246, initial: 8.485864532e-29, kinetic: 0.01104506483, bonds: 1.047203845, contacts: 0.1900257096, damping: 0.9009172899, friction: 0.01778252706, broken_bonds: 0.2795464917, balance_error: 0.000581850614}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 273963894.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.901408451  # neighbours per sphere within 0.1 x their mean radius, over the 142 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.9047909176  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:51:45Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
