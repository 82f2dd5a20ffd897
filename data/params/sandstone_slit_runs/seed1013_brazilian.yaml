test: brazilian
config: <calibration>
sigma_t: 11957524.82  # Pa, 2F/(pi D t)
first_breaks_radius: 0.4712754055  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8260869565  # share within R/2; uniform = 0.25
peak_force: 23478.54509  # N
peak_strain: 0.006682811008
particles: 1204
bonds: 6775
slit_bonds: 4757
coordination_number: 3.352159468
broken_bonds: {tensile: 275, shear: 12}
steps: 27553
dt: 1.968264602e-07  # s
dt_critical: 2.186960669e-07  # s
wall_seconds: 6.992770672
setup_seconds: 0.656982188
particle_steps_per_second: 4744015.435
neighbour_rebuilds: 15
stop_reason: post_peak
energy: {boundary_work: 8.560749195, initial: 5.091392475e-29, kinetic: 0.007114030065, bonds: 0.6958855516, contacts: 2.486418931, damping: 1.83252718, friction: 3.171108685, broken_bonds: 0.3549060275, balance_error: -0.001493886751}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1013
  porosity: 0.3857971624
  mean_overlap: 0.01025879479
  max_overlap: 0.05587399147
  residual_stress: 54476615.82  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.652790751
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1013_brazilian_curve.csv
  curve_png: seed1013_brazilian_curve.png
  breaks_csv: seed1013_brazilian_breaks.csv
  breaks_png: seed1013_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:27:09Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
