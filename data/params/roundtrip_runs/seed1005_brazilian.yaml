test: brazilian
config: <calibration>
sigma_t: 4932042.355  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8511579208  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0  # share within R/2; uniform = 0.25
peak_force: 9684.042521  # N
peak_strain: 0.003559220218
particles: 1204
bonds: 4228
coordination_number: 7.023255814
broken_bonds: {tensile: 76, shear: 71}
steps: 11533
dt: 3.269477875e-07  # s
dt_critical: 3.632753195e-07  # s
wall_seconds: 1.48560843
setup_seconds: 0.657888005
particle_steps_per_second: 9346831.722
neighbour_rebuilds: 17
stop_reason: post_peak
energy: {boundary_work: 0.8917251226, initial: 0, kinetic: 0.00333741564, bonds: 0.1725207061, contacts: 0.1630158657, damping: 0.3078110048, friction: 0.1909839319, broken_bonds: 0.05433113692, balance_error: 0.0003083219844}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3847885768
  mean_overlap: 0.01101227702
  max_overlap: 0.0524507525
  residual_stress: 157138309.8  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.654864256
  from_cache: false
  bulk_coordination: 8.19047619  # neighbours per sphere within 0.1 x their mean radius, over the 147 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8220305545  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:17:04Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
