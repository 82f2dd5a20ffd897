test: brazilian
config: <calibration>
sigma_t: 16670215.96  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.6665999588  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.1428571429  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6018957346  # share within R/2; uniform = 0.25
peak_force: 34085.59591  # N
peak_strain: 0.007186235243
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 503, shear: 0}
steps: 10936
dt: 3.236715547e-07  # s
dt_critical: 3.596350608e-07  # s
wall_seconds: 3.565252616
setup_seconds: 0.002220143
particle_steps_per_second: 3693130.731
neighbour_rebuilds: 6
stop_reason: post_peak
energy: {boundary_work: 7.564899448, initial: 2.89942328e-29, kinetic: 0.01062006958, bonds: 3.363751183, contacts: 0.5769735521, damping: 2.726110349, friction: 0.07726139474, broken_bonds: 0.816707537, balance_error: 0.0008624884189}  # J; balance_error: (sum - work) / work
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
  residual_stress: 93607114.53  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.901408451  # neighbours per sphere within 0.1 x their mean radius, over the 142 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 1.661538186  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 2497382-dirty
  date: 2026-12-25T10:20:42Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
