test: brazilian
config: <calibration>
sigma_t: 6472285.681  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8302697376  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.08333333333  # share within R/2; uniform = 0.25
peak_force: 12708.30322  # N
peak_strain: 0.00344558892
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 167, shear: 60}
steps: 9604
dt: 3.358987061e-07  # s
dt_critical: 3.732207846e-07  # s
wall_seconds: 1.212150301
setup_seconds: 0.003067824
particle_steps_per_second: 9539424.27
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 1.122062563, initial: 7.655723479e-29, kinetic: 0.00164098253, bonds: 0.3171927081, contacts: 0.2273614005, damping: 0.3452241433, friction: 0.1221347385, broken_bonds: 0.109263115, balance_error: 0.0006724444805}  # J; balance_error: (sum - work) / work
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
  residual_stress: 135053629.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.172661871  # neighbours per sphere within 0.1 x their mean radius, over the 139 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7387608982  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:32Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
