test: brazilian
config: <calibration>
sigma_t: 6487945.885  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7757887777  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.2918918919  # share within R/2; uniform = 0.25
peak_force: 12739.05196  # N
peak_strain: 0.003997799503
particles: 1204
bonds: 4184
coordination_number: 6.950166113
broken_bonds: {tensile: 329, shear: 89}
steps: 19801
dt: 1.960673766e-07  # s
dt_critical: 2.178526407e-07  # s
wall_seconds: 2.523206389
setup_seconds: 0.002275074
particle_steps_per_second: 9448455.784
neighbour_rebuilds: 13
stop_reason: post_peak
energy: {boundary_work: 1.407434374, initial: 0, kinetic: 0.005401163619, bonds: 0.2671251466, contacts: 0.1428465891, damping: 0.5643610306, friction: 0.2414458085, broken_bonds: 0.1863333308, balance_error: 5.591414874e-05}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.388578342
  mean_overlap: 0.009575515293
  max_overlap: 0.0467618772
  residual_stress: 133985788.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7722821669  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:16:29Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
