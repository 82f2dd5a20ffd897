test: brazilian
config: <calibration>
sigma_t: 7360444.453  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7991987685  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.2465753425  # share within R/2; uniform = 0.25
peak_force: 14452.19889  # N
peak_strain: 0.003026901488
particles: 1204
bonds: 4154
coordination_number: 6.900332226
broken_bonds: {tensile: 294, shear: 56}
steps: 13921
dt: 2.047730704e-07  # s
dt_critical: 2.275256338e-07  # s
wall_seconds: 1.712837867
setup_seconds: 0.002171598
particle_steps_per_second: 9785446.902
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.123297397, initial: 1.361249647e-28, kinetic: 0.0007123063776, bonds: 0.4315260897, contacts: 0.1453284342, damping: 0.3237182546, friction: 0.08477757251, broken_bonds: 0.1376776159, balance_error: 0.0003942649568}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3940108307
  mean_overlap: 0.00617933747
  max_overlap: 0.0282075697
  residual_stress: 84481388.39  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7723666414  # 1/s
files:
  curve_csv: seed1007_brazilian_curve.csv
  curve_png: seed1007_brazilian_curve.png
  breaks_csv: seed1007_brazilian_breaks.csv
  breaks_png: seed1007_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:40Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
