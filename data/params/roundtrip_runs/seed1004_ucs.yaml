test: ucs
config: <calibration>
E: 2.02525558e+10  # Pa, gauge strain
nu: 0.2059091284
sigma_c: 35041188.79  # Pa
E_platen: 1.732052642e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 14}
peak_force: 68803.21333  # N
peak_strain: 0.002474706246
particles: 4828
bonds: 17377
coordination_number: 7.198425849
broken_bonds: {tensile: 1106, shear: 732}
steps: 13420
dt: 3.22451118e-07  # s
dt_critical: 3.5827902e-07  # s
wall_seconds: 10.19654876
setup_seconds: 0.018688786
particle_steps_per_second: 6354283.346
neighbour_rebuilds: 22
stop_reason: post_peak
energy: {boundary_work: 8.645603288, initial: 0, kinetic: 0.01956321727, bonds: 3.549634131, contacts: 0.8544734031, damping: 2.175786039, friction: 1.368541321, broken_bonds: 0.6808050924, balance_error: 0.0003701205878}  # J; balance_error: (sum - work) / work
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
  residual_stress: 37195964.21  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.913895487  # neighbours per sphere within 0.1 x their mean radius, over the 1684 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4110152773  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:16:59Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
