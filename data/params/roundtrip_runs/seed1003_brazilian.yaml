test: brazilian
config: <calibration>
sigma_t: 7271171.693  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8164666662  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.09473684211  # share within R/2; uniform = 0.25
peak_force: 14276.91224  # N
peak_strain: 0.003670669982
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 209, shear: 93}
steps: 47596
dt: 2.341436496e-07  # s
dt_critical: 2.926795621e-07  # s
wall_seconds: 11.74378891
setup_seconds: 0.007037969
particle_steps_per_second: 4879650.38
neighbour_rebuilds: 4
stop_reason: post_peak
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 90132349.71  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.2128667826  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: ec41607
  date: 2026-12-14T03:51:52Z
  command: ""
