test: brazilian
config: <calibration>
sigma_t: 4806289.215  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8217821517  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.01408450704  # share within R/2; uniform = 0.25
peak_force: 9437.126808  # N
peak_strain: 0.003610052186
particles: 1204
bonds: 4228
coordination_number: 7.023255814
broken_bonds: {tensile: 113, shear: 41}
steps: 11527
dt: 3.266669086e-07  # s
dt_critical: 3.629632318e-07  # s
wall_seconds: 1.455927022
setup_seconds: 0.003087551
particle_steps_per_second: 9532420.094
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 0.8386987736, initial: 0, kinetic: 0.0003850713122, bonds: 0.2094691312, contacts: 0.1353961485, damping: 0.2958439074, friction: 0.1244201849, broken_bonds: 0.07376649023, balance_error: 0.0006941226886}  # J; balance_error: (sum - work) / work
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
  residual_stress: 157408651.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.19047619  # neighbours per sphere within 0.1 x their mean radius, over the 147 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7387608982  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:48Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
