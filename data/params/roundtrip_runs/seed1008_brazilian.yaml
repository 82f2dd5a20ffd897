test: brazilian
config: <calibration>
sigma_t: 6683704.972  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.6780367571  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.1666666667  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5668449198  # share within R/2; uniform = 0.25
peak_force: 13666.1737  # N
peak_strain: 0.003479159907
particles: 1204
bonds: 4184
coordination_number: 6.950166113
broken_bonds: {tensile: 499, shear: 0}
steps: 13285
dt: 3.212886223e-07  # s
dt_critical: 3.569873581e-07  # s
wall_seconds: 1.684580008
setup_seconds: 0.002936345
particle_steps_per_second: 9495031.357
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.177313459, initial: 0, kinetic: 0.0007588335146, bonds: 0.5092661315, contacts: 0.1397545134, damping: 0.39500072, friction: 0.01154033315, broken_bonds: 0.1220214668, balance_error: 0.0008736324536}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.388578342
  mean_overlap: 0.009575515293
  max_overlap: 0.0467618772
  residual_stress: 133514971.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.034722222  # neighbours per sphere within 0.1 x their mean radius, over the 144 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6308847292  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:51:30Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
