test: brazilian
config: <calibration>
sigma_t: 12162622.6  # Pa, 2F/(pi D t)
first_breaks_radius: 0.4712719735  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8  # share within R/2; uniform = 0.25
peak_force: 23881.25364  # N
peak_strain: 0.00673963281
particles: 1204
bonds: 6775
slit_bonds: 4757
coordination_number: 3.352159468
broken_bonds: {tensile: 229, shear: 16}
steps: 48115
dt: 1.9712835e-07  # s
dt_critical: 2.190315e-07  # s
wall_seconds: 9.245719372
setup_seconds: 0.003840822
particle_steps_per_second: 6265651.992
neighbour_rebuilds: 10
stop_reason: post_peak
energy: {boundary_work: 7.688452916, initial: 5.099903098e-29, kinetic: 0.01493419155, bonds: 0.7355541822, contacts: 2.354018409, damping: 1.400464337, friction: 2.822509481, broken_bonds: 0.3520690476, balance_error: -0.001158005048}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1013
  porosity: 0.3857971624
  mean_overlap: 0.01025879479
  max_overlap: 0.05587399147
  residual_stress: 54567677.34  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1013_brazilian_curve.csv
  curve_png: seed1013_brazilian_curve.png
  breaks_csv: seed1013_brazilian_breaks.csv
  breaks_png: seed1013_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:40:20Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
