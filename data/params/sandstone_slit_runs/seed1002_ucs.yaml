test: ucs
config: <calibration>
E: 1.869245637e+10  # Pa, gauge strain
nu: 0.2351237204
sigma_c: 131443086.4  # Pa
E_platen: 1.604254332e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 37}
peak_force: 258087.8966  # N
peak_strain: 0.009094483731
particles: 4828
bonds: 28520
slit_bonds: 20144
coordination_number: 3.469759735
broken_bonds: {tensile: 2262, shear: 665}
steps: 90514
dt: 1.846364047e-07  # s
dt_critical: 2.051515608e-07  # s
wall_seconds: 83.42316588
setup_seconds: 0.015052102
particle_steps_per_second: 5238372.188
neighbour_rebuilds: 514
stop_reason: post_peak
energy: {boundary_work: 138.9064591, initial: 0, kinetic: 0.1698810956, bonds: 15.11183681, contacts: 57.47809042, damping: 14.60164415, friction: 44.87627569, broken_bonds: 6.535388277, balance_error: -0.0009358024361}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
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
  residual_stress: 5812945.169  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:26:27Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
