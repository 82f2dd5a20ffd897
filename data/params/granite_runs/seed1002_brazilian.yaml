test: brazilian
config: <calibration>
sigma_t: 12990201.49  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7196711039  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.125  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5394190871  # share within R/2; uniform = 0.25
peak_force: 25506.20098  # N
peak_strain: 0.00278945841
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 554, shear: 0}
steps: 16075
dt: 2.035763289e-07  # s
dt_critical: 2.26195921e-07  # s
wall_seconds: 2.026864273
setup_seconds: 0.608969923
particle_steps_per_second: 9548888.033
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 2.273406396, initial: 0, kinetic: 0.002774721299, bonds: 0.9392639819, contacts: 0.1740546293, damping: 0.8768531132, friction: 0.01871498812, broken_bonds: 0.2636224584, balance_error: 0.0008258515272}  # J; balance_error: (sum - work) / work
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
  residual_stress: 624398570.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.605750635
  from_cache: false
  bulk_coordination: 8.089041096  # neighbours per sphere within 0.1 x their mean radius, over the 146 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8721086011  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:12:02Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
