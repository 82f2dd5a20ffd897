test: ucs
config: <calibration>
E: 1.846010112e+10  # Pa, gauge strain
nu: 0.2286373889
sigma_c: 127637401.6  # Pa
E_platen: 1.573907928e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 50}
peak_force: 250615.452  # N
peak_strain: 0.008809632281
particles: 4828
bonds: 28271
slit_bonds: 19602
coordination_number: 3.591135046
broken_bonds: {tensile: 2376, shear: 614}
steps: 48097
dt: 1.89208568e-07  # s
dt_critical: 2.102317423e-07  # s
wall_seconds: 68.88991946
setup_seconds: 0.011409758
particle_steps_per_second: 3370773.515
neighbour_rebuilds: 272
stop_reason: post_peak
energy: {boundary_work: 138.2997457, initial: 0, kinetic: 0.1263573561, bonds: 18.12537929, contacts: 54.55101891, damping: 15.35408494, friction: 43.72448686, broken_bonds: 6.284127463, balance_error: -0.0009710131719}  # J; balance_error: (sum - work) / work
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
  residual_stress: 1217250.793  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1015_ucs_curve.csv
  curve_png: seed1015_ucs_curve.png
  breaks_csv: seed1015_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:39:39Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
