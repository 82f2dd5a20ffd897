test: ucs
config: <calibration>
E: 1.959089166e+10  # Pa, gauge strain
nu: 0.2041928428
sigma_c: 34151063.68  # Pa
E_platen: 1.818627722e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 67055.45676  # N
peak_strain: 0.002141776168
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 1666, shear: 433}
steps: 12391
dt: 3.246946752e-07  # s
dt_critical: 3.607718613e-07  # s
wall_seconds: 6.535283108
setup_seconds: 0.010109583
particle_steps_per_second: 9153964.26
neighbour_rebuilds: 10
stop_reason: post_peak
energy: {boundary_work: 8.476896854, initial: 0, kinetic: 0.01377318556, bonds: 3.539913177, contacts: 0.5693075404, damping: 2.456750207, friction: 0.9909417418, broken_bonds: 0.9086788161, balance_error: 0.0002911222736}  # J; balance_error: (sum - work) / work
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
  residual_stress: 15170926.76  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.880685174  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3693804491  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:39Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
