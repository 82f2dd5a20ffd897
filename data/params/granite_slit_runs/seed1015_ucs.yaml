test: ucs
config: <calibration>
E: 4.925028728e+10  # Pa, gauge strain
nu: 0.2536099808
sigma_c: 144539228.4  # Pa
E_platen: 4.164877524e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 26}
peak_force: 283802.1114  # N
peak_strain: 0.003800761985
particles: 4828
bonds: 28271
slit_bonds: 22577
coordination_number: 2.358740679
broken_bonds: {tensile: 1700, shear: 154}
steps: 58241
dt: 1.092212691e-07  # s
dt_critical: 1.213569657e-07  # s
wall_seconds: 123.1547107
setup_seconds: 1.737476215
particle_steps_per_second: 2283205.786
neighbour_rebuilds: 113
stop_reason: post_peak
energy: {boundary_work: 68.10613627, initial: 0, kinetic: 0.03190153415, bonds: 7.057541405, contacts: 29.45035789, damping: 5.428578223, friction: 24.55646718, broken_bonds: 1.525029989, balance_error: -0.0008260642196}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1015
  porosity: 0.3951886926
  mean_overlap: 0.0002875010214
  max_overlap: 0.001511435717
  residual_stress: 3254103.326  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.719738671
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1015_ucs_curve.csv
  curve_png: seed1015_ucs_curve.png
  breaks_csv: seed1015_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:31:25Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
