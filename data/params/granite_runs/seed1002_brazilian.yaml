test: brazilian
config: <calibration>
sigma_t: 12706859.06  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7196761329  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.125  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5495867769  # share within R/2; uniform = 0.25
peak_force: 24949.85942  # N
peak_strain: 0.002729819482
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 486, shear: 0}
steps: 14383
dt: 2.033823645e-07  # s
dt_critical: 2.25980405e-07  # s
wall_seconds: 1.895770668
setup_seconds: 0.003284322
particle_steps_per_second: 9134613.322
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.879929631, initial: 0, kinetic: 0.00108899709, bonds: 0.8441669094, contacts: 0.159739294, damping: 0.6611711414, friction: 0.003009499664, broken_bonds: 0.2126420686, balance_error: 0.001004441191}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3819420795
  mean_overlap: 0.01375776405
  max_overlap: 0.06039988495
  residual_stress: 625590108.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.089041096  # neighbours per sphere within 0.1 x their mean radius, over the 146 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8620126625  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d03da20
  date: 2026-12-24T15:31:33Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
