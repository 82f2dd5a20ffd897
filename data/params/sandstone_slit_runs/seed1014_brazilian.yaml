test: brazilian
config: <calibration>
sigma_t: 11455330.16  # Pa, 2F/(pi D t)
first_breaks_radius: 0.1127503277  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.7666666667  # share within R/2; uniform = 0.25
peak_force: 22492.48818  # N
peak_strain: 0.00676925047
particles: 1204
bonds: 6798
slit_bonds: 4747
coordination_number: 3.406976744
broken_bonds: {tensile: 226, shear: 12}
steps: 24025
dt: 1.874730074e-07  # s
dt_critical: 2.083033415e-07  # s
wall_seconds: 6.009608915
setup_seconds: 0.003386252
particle_steps_per_second: 4813308.222
neighbour_rebuilds: 21
stop_reason: post_peak
energy: {boundary_work: 6.989997033, initial: 3.903003529e-29, kinetic: 0.005078886265, bonds: 0.791442073, contacts: 2.108646289, damping: 1.274619545, friction: 2.490712184, broken_bonds: 0.3185908111, balance_error: -0.0001297918714}  # J; balance_error: (sum - work) / work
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
  residual_stress: 50586503.72  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1014_brazilian_curve.csv
  curve_png: seed1014_brazilian_curve.png
  breaks_csv: seed1014_brazilian_breaks.csv
  breaks_png: seed1014_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:38:23Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
