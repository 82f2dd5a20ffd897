test: brazilian
config: <calibration>
sigma_t: 12104259.72  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2594741665  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.875  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.421686747  # share within R/2; uniform = 0.25
peak_force: 23766.65839  # N
peak_strain: 0.009817282611
particles: 1204
bonds: 6739
slit_bonds: 4726
coordination_number: 3.343853821
broken_bonds: {tensile: 306, shear: 19}
steps: 34766
dt: 1.877084957e-07  # s
dt_critical: 2.085649952e-07  # s
wall_seconds: 8.738259813
setup_seconds: 0.632971481
particle_steps_per_second: 4790228.821
neighbour_rebuilds: 20
stop_reason: post_peak
energy: {boundary_work: 10.43468586, initial: 0, kinetic: 0.006600425307, bonds: 1.044302459, contacts: 2.962000038, damping: 2.111682261, friction: 3.898021153, broken_bonds: 0.4194231703, balance_error: 0.0007037729918}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3940108307
  mean_overlap: 0.00617933747
  max_overlap: 0.0282075697
  residual_stress: 31598017.76  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.627949253
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1007_brazilian_curve.csv
  curve_png: seed1007_brazilian_curve.png
  breaks_csv: seed1007_brazilian_breaks.csv
  breaks_png: seed1007_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:20:49Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
