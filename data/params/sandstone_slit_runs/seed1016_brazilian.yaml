test: brazilian
config: <calibration>
sigma_t: 12161368.98  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2267684399  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.9333333333  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5063291139  # share within R/2; uniform = 0.25
peak_force: 23878.79215  # N
peak_strain: 0.009445596386
particles: 1204
bonds: 6760
slit_bonds: 4780
coordination_number: 3.289036545
broken_bonds: {tensile: 269, shear: 17}
steps: 28221
dt: 1.907859778e-07  # s
dt_critical: 2.119844198e-07  # s
wall_seconds: 6.814560017
setup_seconds: 0.629461173
particle_steps_per_second: 4986100.924
neighbour_rebuilds: 19
stop_reason: post_peak
energy: {boundary_work: 8.596570031, initial: 7.159770668e-30, kinetic: 0.00715633484, bonds: 0.7648496877, contacts: 2.696834908, damping: 1.623181522, friction: 3.108606164, broken_bonds: 0.3909817963, balance_error: -0.0005769300037}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1016
  porosity: 0.385873254
  mean_overlap: 0.01098337502
  max_overlap: 0.05204041823
  residual_stress: 58828391.36  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.624996737
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1016_brazilian_curve.csv
  curve_png: seed1016_brazilian_curve.png
  breaks_csv: seed1016_brazilian_breaks.csv
  breaks_png: seed1016_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:30:06Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
