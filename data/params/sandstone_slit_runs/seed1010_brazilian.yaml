test: brazilian
config: <calibration>
sigma_t: 11351352.95  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3990229662  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.725  # share within R/2; uniform = 0.25
peak_force: 22288.3294  # N
peak_strain: 0.006593778547
particles: 1204
bonds: 6752
slit_bonds: 4786
coordination_number: 3.265780731
broken_bonds: {tensile: 268, shear: 26}
steps: 31624
dt: 1.889831004e-07  # s
dt_critical: 2.099812226e-07  # s
wall_seconds: 7.662115212
setup_seconds: 0.003442438
particle_steps_per_second: 4969293.067
neighbour_rebuilds: 18
stop_reason: post_peak
energy: {boundary_work: 9.542081584, initial: 1.274450132e-29, kinetic: 0.004630605712, bonds: 0.7618241328, contacts: 2.727460703, damping: 1.837383652, friction: 3.77876709, broken_bonds: 0.4384329813, balance_error: 0.0006725556194}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1010
  porosity: 0.3948043094
  mean_overlap: 0.006333241347
  max_overlap: 0.03118204954
  residual_stress: 32381548.27  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1010_brazilian_curve.csv
  curve_png: seed1010_brazilian_curve.png
  breaks_csv: seed1010_brazilian_breaks.csv
  breaks_png: seed1010_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:34:36Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
