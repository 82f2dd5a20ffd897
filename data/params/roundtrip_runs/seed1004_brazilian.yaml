test: brazilian
config: <calibration>
sigma_t: 5932101.53  # Pa, 2F/(pi D t)
first_breaks_radius: 0.9126722007  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.1428571429  # share within R/2; uniform = 0.25
peak_force: 11647.65412  # N
peak_strain: 0.00330241978
particles: 1204
bonds: 4198
coordination_number: 6.973421927
broken_bonds: {tensile: 209, shear: 68}
steps: 25601
dt: 2.029356609e-07  # s
dt_critical: 2.254840677e-07  # s
wall_seconds: 3.150468288
setup_seconds: 0.002097668
particle_steps_per_second: 9783816.621
neighbour_rebuilds: 9
stop_reason: post_peak
energy: {boundary_work: 1.414515858, initial: 7.660140621e-29, kinetic: 0.000576089903, bonds: 0.3097875346, contacts: 0.1970347325, damping: 0.5212960178, friction: 0.2589342484, broken_bonds: 0.1268819796, balance_error: -3.715288015e-06}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3909324504
  mean_overlap: 0.008926129616
  max_overlap: 0.04702194965
  residual_stress: 127447583.6  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7722821669  # 1/s
files:
  curve_csv: seed1004_brazilian_curve.csv
  curve_png: seed1004_brazilian_curve.png
  breaks_csv: seed1004_brazilian_breaks.csv
  breaks_png: seed1004_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:16:04Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
