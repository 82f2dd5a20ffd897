test: brazilian
config: <calibration>
sigma_t: 14769211.99  # Pa, 2F/(pi D t)
first_breaks_radius: 0.630712928  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.25  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5375  # share within R/2; uniform = 0.25
peak_force: 28999.27993  # N
peak_strain: 0.006471243015
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 491, shear: 0}
steps: 11341
dt: 3.368293782e-07  # s
dt_critical: 3.742548647e-07  # s
wall_seconds: 1.469797979
setup_seconds: 0.622790204
particle_steps_per_second: 9290095.779
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 6.597507821, initial: 3.78941975e-29, kinetic: 0.01399508999, bonds: 2.613289085, contacts: 0.4854539358, damping: 2.679895055, friction: 0.01637749987, broken_bonds: 0.7953059212, balance_error: 0.001032020844}  # J; balance_error: (sum - work) / work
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
  residual_stress: 141561877.6  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.619937667
  from_cache: false
  bulk_coordination: 8.172661871  # neighbours per sphere within 0.1 x their mean radius, over the 139 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 1.593020857  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:35:56Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
