test: brazilian
config: <calibration>
sigma_t: 5724246.371  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8511503976  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.08988764045  # share within R/2; uniform = 0.25
peak_force: 11239.53147  # N
peak_strain: 0.003525864639
particles: 1204
bonds: 4198
coordination_number: 6.973421927
broken_bonds: {tensile: 180, shear: 66}
steps: 14701
dt: 3.331186817e-07  # s
dt_critical: 3.701318685e-07  # s
wall_seconds: 1.843478421
setup_seconds: 0.00306547
particle_steps_per_second: 9601416.43
neighbour_rebuilds: 8
stop_reason: post_peak
energy: {boundary_work: 1.265748723, initial: 7.655723479e-29, kinetic: 0.0003924899213, bonds: 0.2935637602, contacts: 0.1852328652, damping: 0.4548820977, friction: 0.2116429835, broken_bonds: 0.1199127313, balance_error: -9.622355247e-05}  # J; balance_error: (sum - work) / work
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
  residual_stress: 127374092.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.177777778  # neighbours per sphere within 0.1 x their mean radius, over the 135 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7387608982  # 1/s
files:
  curve_csv: seed1004_brazilian_curve.csv
  curve_png: seed1004_brazilian_curve.png
  breaks_csv: seed1004_brazilian_breaks.csv
  breaks_png: seed1004_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:44Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
