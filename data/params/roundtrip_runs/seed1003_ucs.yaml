test: ucs
config: <calibration>
E: 1.986644398e+10  # Pa, gauge strain
nu: 0.2016905458
sigma_c: 35838437.76  # Pa
E_platen: 1.847498581e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 70368.60801  # N
peak_strain: 0.002222703515
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 1086, shear: 677}
steps: 15237
dt: 1.979117012e-07  # s
dt_critical: 2.199018902e-07  # s
wall_seconds: 6.910763069
setup_seconds: 0.013285684
particle_steps_per_second: 10644878.9
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 8.731226533, initial: 0, kinetic: 0.02839162843, bonds: 3.197568284, contacts: 0.6568001347, damping: 2.764556987, friction: 1.146664513, broken_bonds: 0.9385584938, balance_error: 0.0001504379987}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.389613447
  mean_overlap: 0.001152372156
  max_overlap: 0.007282509054
  residual_stress: 15211765.52  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4306777518  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: a650db6
  date: 2026-12-15T06:44:52Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
