test: brazilian
config: <calibration>
sigma_t: 5522292.416  # Pa, 2F/(pi D t)
first_breaks_radius: 0.9096828477  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.02941176471  # share within R/2; uniform = 0.25
peak_force: 10842.99581  # N
peak_strain: 0.00317090482
particles: 1204
bonds: 4198
coordination_number: 6.973421927
broken_bonds: {tensile: 165, shear: 112}
steps: 14881
dt: 3.328716599e-07  # s
dt_critical: 3.698573999e-07  # s
wall_seconds: 1.863151258
setup_seconds: 0.646406186
particle_steps_per_second: 9616355.045
neighbour_rebuilds: 9
stop_reason: post_peak
energy: {boundary_work: 1.450214329, initial: 7.642575155e-29, kinetic: 0.001114976996, bonds: 0.2575873172, contacts: 0.2075988128, damping: 0.467380836, friction: 0.4166227247, broken_bonds: 0.09972643087, balance_error: -0.0001263467568}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3909324504
  mean_overlap: 0.008926129616
  max_overlap: 0.04702194965
  residual_stress: 127155333.6  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.643038127
  from_cache: false
  bulk_coordination: 8.177777778  # neighbours per sphere within 0.1 x their mean radius, over the 135 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8220305545  # 1/s
files:
  curve_csv: seed1004_brazilian_curve.csv
  curve_png: seed1004_brazilian_curve.png
  breaks_csv: seed1004_brazilian_breaks.csv
  breaks_png: seed1004_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:17:01Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
