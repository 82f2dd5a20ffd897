test: brazilian
config: <calibration>
sigma_t: 7399650.703  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7674166841  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.3867924528  # share within R/2; uniform = 0.25
peak_force: 14529.18018  # N
peak_strain: 0.003106128551
particles: 1204
bonds: 4152
coordination_number: 6.897009967
broken_bonds: {tensile: 286, shear: 47}
steps: 8965
dt: 3.161692526e-07  # s
dt_critical: 3.512991696e-07  # s
wall_seconds: 1.12076233
setup_seconds: 0.002983985
particle_steps_per_second: 9630819.765
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 1.07244674, initial: 0, kinetic: 0.00507930328, bonds: 0.4081288532, contacts: 0.126661031, damping: 0.3423529518, friction: 0.06241185335, broken_bonds: 0.1287401159, balance_error: 0.000864722499}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3938474872
  mean_overlap: 0.006849583576
  max_overlap: 0.03303617497
  residual_stress: 92688593.81  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.104895105  # neighbours per sphere within 0.1 x their mean radius, over the 143 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7387608982  # 1/s
files:
  curve_csv: seed1006_brazilian_curve.csv
  curve_png: seed1006_brazilian_curve.png
  breaks_csv: seed1006_brazilian_breaks.csv
  breaks_png: seed1006_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:51Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
