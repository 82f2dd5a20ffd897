test: brazilian
config: <calibration>
sigma_t: 6006489.425  # Pa, 2F/(pi D t)
first_breaks_radius: 0.861592348  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.01612903226  # share within R/2; uniform = 0.25
peak_force: 11793.71441  # N
peak_strain: 0.003043369616
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 171, shear: 92}
steps: 9631
dt: 3.361875229e-07  # s
dt_critical: 3.735416921e-07  # s
wall_seconds: 1.784658997
setup_seconds: 0.002988783
particle_steps_per_second: 6497445.181
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 1.259019612, initial: 7.642575155e-29, kinetic: 0.001540480668, bonds: 0.3000287109, contacts: 0.272766291, damping: 0.3775447892, friction: 0.2205742634, broken_bonds: 0.08767224135, balance_error: 0.0008793864547}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3860261053
  mean_overlap: 0.009470145473
  max_overlap: 0.04451612685
  residual_stress: 134821681.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.172661871  # neighbours per sphere within 0.1 x their mean radius, over the 139 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8220305545  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:16:47Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
