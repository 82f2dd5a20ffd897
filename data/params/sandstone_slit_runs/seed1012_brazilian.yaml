test: brazilian
config: <calibration>
sigma_t: 11472182.64  # Pa, 2F/(pi D t)
first_breaks_radius: 0.30072158  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8043478261  # share within R/2; uniform = 0.25
peak_force: 22525.57795  # N
peak_strain: 0.005919432142
particles: 1204
bonds: 6673
slit_bonds: 4613
coordination_number: 3.42192691
broken_bonds: {tensile: 205, shear: 8}
steps: 45523
dt: 1.931199127e-07  # s
dt_critical: 2.145776808e-07  # s
wall_seconds: 8.449333097
setup_seconds: 0.004247747
particle_steps_per_second: 6486866.049
neighbour_rebuilds: 45
stop_reason: post_peak
energy: {boundary_work: 6.729078301, initial: 3.187439436e-30, kinetic: 0.006050165207, bonds: 0.8652958203, contacts: 2.142591249, damping: 1.088503693, friction: 2.352207846, broken_bonds: 0.2658693759, balance_error: -0.001272113671}  # J; balance_error: (sum - work) / work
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
  residual_stress: 14356251.38  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1012_brazilian_curve.csv
  curve_png: seed1012_brazilian_curve.png
  breaks_csv: seed1012_brazilian_breaks.csv
  breaks_png: seed1012_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:38:36Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
