test: ucs
config: <calibration>
E: 5.017731063e+10  # Pa, gauge strain
nu: 0.2504252883
sigma_c: 150229032.7  # Pa
E_platen: 4.265558124e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 24}
peak_force: 294974.016  # N
peak_strain: 0.004007320921
particles: 4828
bonds: 28520
slit_bonds: 22925
coordination_number: 2.317729909
broken_bonds: {tensile: 1765, shear: 168}
steps: 62101
dt: 1.065540504e-07  # s
dt_critical: 1.183933894e-07  # s
wall_seconds: 119.610213
setup_seconds: 0.02928804
particle_steps_per_second: 2506672.47
neighbour_rebuilds: 66
stop_reason: post_peak
energy: {boundary_work: 74.60583195, initial: 0, kinetic: 0.05591978229, bonds: 5.993586723, contacts: 32.45236323, damping: 6.43644619, friction: 27.93835861, broken_bonds: 1.668329814, balance_error: -0.0008153197049}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 15533467.49  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:11:36Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
