test: ucs
config: <calibration>
E: 1.927051877e+10  # Pa, gauge strain
nu: 0.2321209346
sigma_c: 80792495.61  # Pa
E_platen: 1.797791759e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 22}
peak_force: 158635.6942  # N
peak_strain: 0.006262303274
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 3750, shear: 0}
steps: 64546
dt: 1.903550745e-07  # s
dt_critical: 2.115056383e-07  # s
wall_seconds: 58.67383632
setup_seconds: 0.009121926
particle_steps_per_second: 5311193.328
neighbour_rebuilds: 28
stop_reason: post_peak
energy: {boundary_work: 62.76204463, initial: 0, kinetic: 0.05899129543, bonds: 30.47901547, contacts: 2.017536467, damping: 23.08242919, friction: 1.205195375, broken_bonds: 5.932700708, balance_error: 0.0002202585762}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3875792517
  mean_overlap: 0.002107733774
  max_overlap: 0.01260227749
  residual_stress: 29724156.13  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4008859809  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: b8e176d
  date: 2026-12-15T02:34:52Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
