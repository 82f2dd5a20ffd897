test: brazilian
config: <calibration>
sigma_t: 11085749.72  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3642451676  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6785714286  # share within R/2; uniform = 0.25
peak_force: 21766.81868  # N
peak_strain: 0.005682490658
particles: 1204
bonds: 6751
slit_bonds: 4710
coordination_number: 3.390365449
broken_bonds: {tensile: 211, shear: 11}
steps: 20917
dt: 1.907653091e-07  # s
dt_critical: 2.119614545e-07  # s
wall_seconds: 5.125032476
setup_seconds: 0.003330076
particle_steps_per_second: 4913933.349
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 6.808199556, initial: 5.416413061e-29, kinetic: 0.005726943497, bonds: 0.6436289668, contacts: 2.150460931, damping: 1.314384721, friction: 2.396163308, broken_bonds: 0.2894260421, balance_error: -0.001235076028}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3938474872
  mean_overlap: 0.006849583576
  max_overlap: 0.03303617497
  residual_stress: 34717258.23  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1006_brazilian_curve.csv
  curve_png: seed1006_brazilian_curve.png
  breaks_csv: seed1006_brazilian_breaks.csv
  breaks_png: seed1006_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:30:55Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
