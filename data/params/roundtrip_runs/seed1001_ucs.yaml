test: ucs
config: <calibration>
E: 2.048488282e+10  # Pa, gauge strain
nu: 0.2048564304
sigma_c: 35314818.16  # Pa
E_platen: 1.808043909e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 69340.48333  # N
peak_strain: 0.002221375186
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 1014, shear: 668}
steps: 13913
dt: 1.957887624e-07  # s
dt_critical: 2.175430693e-07  # s
wall_seconds: 11.26431218
setup_seconds: 0.010841315
particle_steps_per_second: 5963254.827
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 8.347159239, initial: 1.03204019e-27, kinetic: 0.02106454995, bonds: 3.087945417, contacts: 0.6071120815, damping: 2.441061827, friction: 1.285763528, broken_bonds: 0.9055360075, balance_error: 0.0001586373227}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3875792517
  mean_overlap: 0.002107733774
  max_overlap: 0.01260227749
  residual_stress: 28509550.78  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4306777518  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: a650db6
  date: 2026-12-15T06:44:39Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
