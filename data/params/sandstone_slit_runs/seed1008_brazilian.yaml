test: brazilian
config: <calibration>
sigma_t: 11982878.78  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3219407748  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8666666667  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4713375796  # share within R/2; uniform = 0.25
peak_force: 23528.32746  # N
peak_strain: 0.009463231963
particles: 1204
bonds: 6785
slit_bonds: 4764
coordination_number: 3.357142857
broken_bonds: {tensile: 252, shear: 14}
steps: 25705
dt: 1.867056778e-07  # s
dt_critical: 2.074507531e-07  # s
wall_seconds: 6.261794459
setup_seconds: 0.003416469
particle_steps_per_second: 4942484.172
neighbour_rebuilds: 21
stop_reason: post_peak
energy: {boundary_work: 8.311198343, initial: 0, kinetic: 0.03732370093, bonds: 0.7680270788, contacts: 2.434181347, damping: 1.826572558, friction: 2.887873439, broken_bonds: 0.3452785888, balance_error: -0.001436812106}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.388578342
  mean_overlap: 0.009575515293
  max_overlap: 0.0467618772
  residual_stress: 50156515.6  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:32:42Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
