test: brazilian
config: <calibration>
sigma_t: 12912767.56  # Pa, 2F/(pi D t)
first_breaks_radius: 0.717252829  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.08108108108  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5226666667  # share within R/2; uniform = 0.25
peak_force: 25354.15982  # N
peak_strain: 0.003490107014
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 613, shear: 0}
steps: 17203
dt: 2.060187376e-07  # s
dt_critical: 2.289097085e-07  # s
wall_seconds: 2.174441948
setup_seconds: 0.003072262
particle_steps_per_second: 9525392.029
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 2.691586325, initial: 1.110663119e-28, kinetic: 0.006138750625, bonds: 1.054539563, contacts: 0.1916063835, damping: 1.121593927, friction: 0.01551155246, broken_bonds: 0.304709863, balance_error: 0.000933915626}  # J; balance_error: (sum - work) / work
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
  residual_stress: 414911957.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.172661871  # neighbours per sphere within 0.1 x their mean radius, over the 139 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8620126625  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d03da20
  date: 2026-12-24T15:31:35Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
