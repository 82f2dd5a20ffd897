test: ucs
config: <calibration>
E: 1.96030184e+10  # Pa, gauge strain
nu: 0.2101655909
sigma_c: 34031141.05  # Pa
E_platen: 1.793907753e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 66819.98923  # N
peak_strain: 0.002119097459
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 1258, shear: 441}
steps: 19825
dt: 1.90911612e-07  # s
dt_critical: 2.121240133e-07  # s
wall_seconds: 9.739760842
setup_seconds: 0.007796062
particle_steps_per_second: 9827253.621
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 8.020600716, initial: 1.667530818e-27, kinetic: 0.01628139205, bonds: 3.400158502, contacts: 0.5641341843, damping: 2.366434411, friction: 0.8785358419, broken_bonds: 0.7963366948, balance_error: 0.00015962766}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 15515725.31  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861833207  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:04Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
