test: brazilian
config: <calibration>
sigma_t: 15343028.27  # Pa, 2F/(pi D t)
first_breaks_radius: 0.5759932037  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.2962962963  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5797101449  # share within R/2; uniform = 0.25
peak_force: 30125.96556  # N
peak_strain: 0.007487806625
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 460, shear: 0}
steps: 62791
dt: 2.274579936e-07  # s
dt_critical: 2.84322492e-07  # s
wall_seconds: 17.03235386
setup_seconds: 0.950679222
particle_steps_per_second: 4438632.771
neighbour_rebuilds: 3
stop_reason: post_peak
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3860261053
  mean_overlap: 0.009470145473
  max_overlap: 0.04451612685
  residual_stress: 141253857.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.946886141
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.401947669  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: e78b065
  date: 2026-12-14T02:52:02Z
  command: ""
