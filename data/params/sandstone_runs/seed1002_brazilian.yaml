test: brazilian
config: <calibration>
sigma_t: 15702280.18  # Pa, 2F/(pi D t)
first_breaks_radius: 0.6731284233  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.1851851852  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6459854015  # share within R/2; uniform = 0.25
peak_force: 30831.35504  # N
peak_strain: 0.006992296522
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 451, shear: 0}
steps: 65755
dt: 2.210985892e-07  # s
dt_critical: 2.763732365e-07  # s
wall_seconds: 13.44369872
setup_seconds: 0.671502472
particle_steps_per_second: 5888931.435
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
  seed: 1002
  porosity: 0.3819420795
  mean_overlap: 0.01375776405
  max_overlap: 0.06039988495
  residual_stress: 212977751.9  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.666681945
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.401947669  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: e78b065
  date: 2026-12-14T02:51:56Z
  command: ""
