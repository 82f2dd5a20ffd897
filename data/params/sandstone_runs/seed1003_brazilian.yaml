test: brazilian
config: <calibration>
sigma_t: 15985412.03  # Pa, 2F/(pi D t)
first_breaks_radius: 0.6652359236  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.08333333333  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6015625  # share within R/2; uniform = 0.25
peak_force: 31387.28312  # N
peak_strain: 0.006433818166
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 461, shear: 0}
steps: 55276
dt: 2.256040379e-07  # s
dt_critical: 2.820050474e-07  # s
wall_seconds: 10.90795075
setup_seconds: 0.699481078
particle_steps_per_second: 6101265.538
neighbour_rebuilds: 4
stop_reason: post_peak
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 93350873.02  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.694865782
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.401947669  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: e78b065
  date: 2026-12-14T02:53:32Z
  command: ""
