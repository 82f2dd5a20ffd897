test: ucs
config: <calibration>
E: 1.880536867e+10  # Pa, gauge strain
nu: 0.211922411
sigma_c: 35129686.65  # Pa
E_platen: 1.794625013e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 68976.97846  # N
peak_strain: 0.002129913439
particles: 4828
bonds: 16897
coordination_number: 6.99958575
broken_bonds: {tensile: 1657, shear: 570}
steps: 20736
dt: 1.994388032e-07  # s
dt_critical: 2.215986702e-07  # s
wall_seconds: 10.26034128
setup_seconds: 0.006931263
particle_steps_per_second: 9757317.545
neighbour_rebuilds: 14
stop_reason: post_peak
energy: {boundary_work: 8.929498705, initial: 0, kinetic: 0.01329208309, bonds: 3.580073767, contacts: 0.5508962643, damping: 2.665555412, friction: 1.07567648, broken_bonds: 1.045871793, balance_error: 0.0002090928769}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3951547247
  mean_overlap: 0.0002961054734
  max_overlap: 0.001807906303
  residual_stress: 3543700.703  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861410834  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:16:21Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
