test: brazilian
config: <calibration>
sigma_t: 17129781.26  # Pa, 2F/(pi D t)
first_breaks_radius: 0.6660969687  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.1304347826  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6260504202  # share within R/2; uniform = 0.25
peak_force: 33634.24685  # N
peak_strain: 0.007219857714
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 514, shear: 0}
steps: 10897
dt: 3.237626694e-07  # s
dt_critical: 3.597362993e-07  # s
wall_seconds: 0.913677997
setup_seconds: 0.609184469
particle_steps_per_second: 14359531.52
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 6.880819015, initial: 2.897791573e-29, kinetic: 0.004830299839, bonds: 3.190742096, contacts: 0.5199195394, damping: 2.350973307, friction: 0.04542654361, broken_bonds: 0.7749669297, balance_error: 0.0008777589571}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 93554435.33  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.605869397
  from_cache: false
  bulk_coordination: 7.901408451  # neighbours per sphere within 0.1 x their mean radius, over the 142 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 1.593020857  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:36:05Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
