test: ucs
config: <calibration>
E: 1.902775874e+10  # Pa, gauge strain
nu: 0.2035879735
sigma_c: 34159685.96  # Pa
E_platen: 1.797224652e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 67072.38657  # N
peak_strain: 0.002100567
particles: 4828
bonds: 16924
coordination_number: 7.010770505
broken_bonds: {tensile: 1296, shear: 473}
steps: 18481
dt: 1.940877793e-07  # s
dt_critical: 2.156530881e-07  # s
wall_seconds: 9.122512751
setup_seconds: 0.006674937
particle_steps_per_second: 9780887.178
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 8.198799961, initial: 0, kinetic: 0.02594068034, bonds: 3.346548358, contacts: 0.5301951766, damping: 2.494199979, friction: 0.9634304196, broken_bonds: 0.8391145413, balance_error: 7.674210653e-05}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 4176987.839  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861410834  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:16:08Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
