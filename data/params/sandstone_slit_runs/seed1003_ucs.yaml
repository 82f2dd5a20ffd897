test: ucs
config: <calibration>
E: 1.884697267e+10  # Pa, gauge strain
nu: 0.228288517
sigma_c: 130968266.9  # Pa
E_platen: 1.609258815e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 61}
peak_force: 257155.5908  # N
peak_strain: 0.00921264461
particles: 4828
bonds: 28506
slit_bonds: 19976
coordination_number: 3.533554267
broken_bonds: {tensile: 2452, shear: 668}
steps: 52871
dt: 1.854556971e-07  # s
dt_critical: 2.060618857e-07  # s
wall_seconds: 79.63179899
setup_seconds: 0.012478154
particle_steps_per_second: 3205518.288
neighbour_rebuilds: 354
stop_reason: post_peak
energy: {boundary_work: 148.201398, initial: 0, kinetic: 0.1508627932, bonds: 16.55785837, contacts: 61.7981455, damping: 16.4139876, friction: 46.4600053, broken_bonds: 6.68177501, balance_error: -0.000936316698}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.389613447
  mean_overlap: 0.001152372156
  max_overlap: 0.007282509054
  residual_stress: 5682392.625  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:28:44Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
