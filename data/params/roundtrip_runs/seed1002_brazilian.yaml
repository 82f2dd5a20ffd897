test: brazilian
config: <calibration>
sigma_t: 6760764.877  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7989429929  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.1531531532  # share within R/2; uniform = 0.25
peak_force: 13274.7308  # N
peak_strain: 0.003344683912
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 321, shear: 80}
steps: 58255
dt: 2.294676598e-07  # s
dt_critical: 2.868345747e-07  # s
wall_seconds: 15.33661906
setup_seconds: 0.003817378
particle_steps_per_second: 4573303.915
neighbour_rebuilds: 2
stop_reason: post_peak
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3819420795
  mean_overlap: 0.01375776405
  max_overlap: 0.06039988495
  residual_stress: 205634769.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.2128667826  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: ec41607
  date: 2026-12-14T03:51:12Z
  command: ""
