test: ucs
config: <calibration>
E: 2.019552931e+10  # Pa, gauge strain
nu: 0.2076878321
sigma_c: 35228558  # Pa
E_platen: 1.806209881e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 69171.1119  # N
peak_strain: 0.002261448138
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 1187, shear: 461}
steps: 17491
dt: 1.959955742e-07  # s
dt_critical: 2.177728602e-07  # s
wall_seconds: 8.433864393
setup_seconds: 0.007441601
particle_steps_per_second: 10012794.14
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 8.24070173, initial: 1.02986335e-27, kinetic: 0.01998134824, bonds: 3.586185471, contacts: 0.6208046848, damping: 2.337165792, friction: 0.8784141919, broken_bonds: 0.7988460525, balance_error: 8.443597379e-05}  # J; balance_error: (sum - work) / work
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
  residual_stress: 28449416.76  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861410834  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:15:45Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
