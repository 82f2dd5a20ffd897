test: brazilian
config: <calibration>
sigma_t: 11357211.84  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3007226615  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8048780488  # share within R/2; uniform = 0.25
peak_force: 22299.8333  # N
peak_strain: 0.005831753639
particles: 1204
bonds: 6673
slit_bonds: 4613
coordination_number: 3.42192691
broken_bonds: {tensile: 196, shear: 10}
steps: 24847
dt: 1.930693191e-07  # s
dt_critical: 2.145214657e-07  # s
wall_seconds: 6.192956104
setup_seconds: 0.002988174
particle_steps_per_second: 4830615.218
neighbour_rebuilds: 47
stop_reason: post_peak
energy: {boundary_work: 7.267262972, initial: 3.18612533e-30, kinetic: 0.009330332039, bonds: 0.8221451345, contacts: 2.263363268, damping: 1.238626813, friction: 2.661023169, broken_bonds: 0.2642573129, balance_error: -0.001171960158}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1012
  porosity: 0.4019549054
  mean_overlap: 0.002983113007
  max_overlap: 0.01383097322
  residual_stress: 14350332.64  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1012_brazilian_curve.csv
  curve_png: seed1012_brazilian_curve.png
  breaks_csv: seed1012_brazilian_breaks.csv
  breaks_png: seed1012_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:36:30Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
