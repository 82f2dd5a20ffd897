test: brazilian
config: <calibration>
sigma_t: 11494392.84  # Pa, 2F/(pi D t)
first_breaks_radius: 0.1127793229  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 1  # share within R/2; uniform = 0.25
peak_force: 22569.18756  # N
peak_strain: 0.006610463197
particles: 1204
bonds: 6798
slit_bonds: 4747
coordination_number: 3.406976744
broken_bonds: {tensile: 161, shear: 6}
steps: 34197
dt: 1.875221345e-07  # s
dt_critical: 2.083579272e-07  # s
wall_seconds: 6.499592171
setup_seconds: 0.003709963
particle_steps_per_second: 6334734.075
neighbour_rebuilds: 11
stop_reason: post_peak
energy: {boundary_work: 5.268822659, initial: 3.904613309e-29, kinetic: 0.007504911776, bonds: 0.7340314527, contacts: 1.768970325, damping: 0.8146469929, friction: 1.708584075, broken_bonds: 0.2289621399, balance_error: -0.001162073894}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1014
  porosity: 0.3866569969
  mean_overlap: 0.009548119565
  max_overlap: 0.04075230226
  residual_stress: 50607367.94  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1014_brazilian_curve.csv
  curve_png: seed1014_brazilian_curve.png
  breaks_csv: seed1014_brazilian_breaks.csv
  breaks_png: seed1014_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:40:55Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
