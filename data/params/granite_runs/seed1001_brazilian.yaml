test: brazilian
config: <calibration>
sigma_t: 12742702.46  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7112290165  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.09375  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5093167702  # share within R/2; uniform = 0.25
peak_force: 25020.23777  # N
peak_strain: 0.003299117391
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 638, shear: 0}
steps: 17527
dt: 2.062152163e-07  # s
dt_critical: 2.291280181e-07  # s
wall_seconds: 2.260279833
setup_seconds: 0.002964728
particle_steps_per_second: 9336236.908
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 2.795435138, initial: 1.108547682e-28, kinetic: 0.003757387509, bonds: 1.059079788, contacts: 0.1837642889, damping: 1.184837456, friction: 0.03717200935, broken_bonds: 0.3284314614, balance_error: 0.0005749564001}  # J; balance_error: (sum - work) / work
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
  residual_stress: 414121690.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.172661871  # neighbours per sphere within 0.1 x their mean radius, over the 139 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8721086011  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:12:00Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
