test: ucs
config: <calibration>
E: 1.884276975e+10  # Pa, gauge strain
nu: 0.2314459624
sigma_c: 125794786.9  # Pa
E_platen: 1.5958919e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 55}
peak_force: 246997.4864  # N
peak_strain: 0.008568135386
particles: 4828
bonds: 28420
slit_bonds: 19819
coordination_number: 3.562966031
broken_bonds: {tensile: 2013, shear: 537}
steps: 89818
dt: 1.902114554e-07  # s
dt_critical: 2.113460615e-07  # s
wall_seconds: 81.40150893
setup_seconds: 0.011921474
particle_steps_per_second: 5327189.996
neighbour_rebuilds: 215
stop_reason: post_peak
energy: {boundary_work: 125.3882541, initial: 1.147478197e-28, kinetic: 0.08046275566, bonds: 16.47426611, contacts: 52.04342488, damping: 13.74836062, friction: 37.48876288, broken_bonds: 5.431063955, balance_error: -0.0009722833183}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1011
  porosity: 0.3920293427
  mean_overlap: 0.0006483026244
  max_overlap: 0.00373171643
  residual_stress: 3130920.237  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1011_ucs_curve.csv
  curve_png: seed1011_ucs_curve.png
  breaks_csv: seed1011_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:38:05Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
