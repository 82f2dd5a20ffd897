test: brazilian
config: <calibration>
sigma_t: 6360890.29  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8578086222  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.03947368421  # share within R/2; uniform = 0.25
peak_force: 12489.57888  # N
peak_strain: 0.003346615377
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 163, shear: 78}
steps: 50198
dt: 2.360677817e-07  # s
dt_critical: 2.950847271e-07  # s
wall_seconds: 12.00032226
setup_seconds: 0.004613372
particle_steps_per_second: 5036397.415
neighbour_rebuilds: 5
stop_reason: post_peak
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3860261053
  mean_overlap: 0.009470145473
  max_overlap: 0.04451612685
  residual_stress: 136383749.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.2128667826  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: ec41607
  date: 2026-12-14T03:50:55Z
  command: ""
