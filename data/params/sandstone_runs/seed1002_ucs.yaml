test: ucs
config: <calibration>
E: 1.8867387e+10  # Pa, gauge strain
nu: 0.2332813106
sigma_c: 78668987.78  # Pa
E_platen: 1.741931027e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 28}
peak_force: 154466.1963  # N
peak_strain: 0.006039827375
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 3669, shear: 0}
steps: 66301
dt: 1.831088664e-07  # s
dt_critical: 2.03454296e-07  # s
wall_seconds: 66.4058386
setup_seconds: 0.01481342
particle_steps_per_second: 4820377.767
neighbour_rebuilds: 33
stop_reason: post_peak
energy: {boundary_work: 58.92113308, initial: 0, kinetic: 0.09006606715, bonds: 27.85020505, contacts: 1.810411646, damping: 22.55708884, friction: 1.110821629, broken_bonds: 5.516399376, balance_error: 0.000235221589}  # J; balance_error: (sum - work) / work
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
  residual_stress: 16217529.03  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4008859809  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: b8e176d
  date: 2026-12-15T02:34:59Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
