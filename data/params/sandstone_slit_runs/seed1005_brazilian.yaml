test: brazilian
config: <calibration>
sigma_t: 9818773.019  # Pa, 2F/(pi D t)
first_breaks_radius: 0.4164847586  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.5  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.7230769231  # share within R/2; uniform = 0.25
peak_force: 19279.11574  # N
peak_strain: 0.007319502427
particles: 1204
bonds: 6743
slit_bonds: 4700
coordination_number: 3.393687708
broken_bonds: {tensile: 242, shear: 6}
steps: 26461
dt: 1.886052084e-07  # s
dt_critical: 2.095613427e-07  # s
wall_seconds: 6.518787651
setup_seconds: 0.665591129
particle_steps_per_second: 4887265.195
neighbour_rebuilds: 24
stop_reason: post_peak
energy: {boundary_work: 6.319619064, initial: 3.182120297e-30, kinetic: 0.008002430976, bonds: 0.7415606832, contacts: 1.699105203, damping: 1.286896745, friction: 2.272406908, broken_bonds: 0.3033581642, balance_error: -0.001311618612}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3847885768
  mean_overlap: 0.01101227702
  max_overlap: 0.0524507525
  residual_stress: 58884563.85  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.660802215
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:18:51Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
