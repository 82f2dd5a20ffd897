test: brazilian
config: <calibration>
sigma_t: 12540626.15  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3213637495  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8571428571  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4468085106  # share within R/2; uniform = 0.25
peak_force: 24623.46187  # N
peak_strain: 0.009915988767
particles: 1204
bonds: 6753
slit_bonds: 4789
coordination_number: 3.262458472
broken_bonds: {tensile: 217, shear: 17}
steps: 28561
dt: 1.934243569e-07  # s
dt_critical: 2.149159521e-07  # s
wall_seconds: 7.323729677
setup_seconds: 0.003517342
particle_steps_per_second: 4695345.885
neighbour_rebuilds: 42
stop_reason: post_peak
energy: {boundary_work: 9.001307513, initial: 1.352401126e-29, kinetic: 0.006161601976, bonds: 0.7059011305, contacts: 2.921706997, damping: 1.582736878, friction: 3.433481522, broken_bonds: 0.3411333777, balance_error: -0.001131614037}  # J; balance_error: (sum - work) / work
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
  residual_stress: 50521835.87  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:14:40Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
