test: ucs
config: <calibration>
E: 1.864595416e+10  # Pa, gauge strain
nu: 0.2270351757
sigma_c: 76913004.46  # Pa
E_platen: 1.762760925e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 18}
peak_force: 151018.3311  # N
peak_strain: 0.005452369891
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 4062, shear: 0}
steps: 19393
dt: 3.212647763e-07  # s
dt_critical: 3.569608626e-07  # s
wall_seconds: 5.442412224
setup_seconds: 1.67866588
particle_steps_per_second: 17203658.99
neighbour_rebuilds: 29
stop_reason: post_peak
energy: {boundary_work: 63.18270465, initial: 0, kinetic: 0.08461822457, bonds: 30.21548229, contacts: 1.8578391, damping: 24.20609939, friction: 0.7253806388, broken_bonds: 6.130851715, balance_error: 0.0005945725904}  # J; balance_error: (sum - work) / work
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
  residual_stress: 15902015.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.671577714
  from_cache: false
  bulk_coordination: 7.880685174  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7965104285  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:36:03Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
