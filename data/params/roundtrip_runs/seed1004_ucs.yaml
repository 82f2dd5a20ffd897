test: ucs
config: <calibration>
E: 2.026723102e+10  # Pa, gauge strain
nu: 0.2057015028
sigma_c: 36278053.38  # Pa
E_platen: 1.748724809e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 22}
peak_force: 71231.79127  # N
peak_strain: 0.002591980958
particles: 4828
bonds: 17377
coordination_number: 7.198425849
broken_bonds: {tensile: 1712, shear: 485}
steps: 17011
dt: 3.221741021e-07  # s
dt_critical: 3.579712246e-07  # s
wall_seconds: 8.733830752
setup_seconds: 0.013964753
particle_steps_per_second: 9403560.744
neighbour_rebuilds: 20
stop_reason: post_peak
energy: {boundary_work: 9.332903505, initial: 0, kinetic: 0.02503839631, bonds: 3.953720872, contacts: 0.767872799, damping: 2.748760646, friction: 0.8667123731, broken_bonds: 0.9735768583, balance_error: 0.0002977036389}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3856780634
  mean_overlap: 0.002724906962
  max_overlap: 0.01517647575
  residual_stress: 37259956.33  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.913895487  # neighbours per sphere within 0.1 x their mean radius, over the 1684 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3693804491  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:42Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
