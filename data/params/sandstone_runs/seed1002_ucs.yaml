test: ucs
config: <calibration>
E: 1.884147252e+10  # Pa, gauge strain
nu: 0.2334417453
sigma_c: 77164967.08  # Pa
E_platen: 1.743284475e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 25}
peak_force: 151513.0586  # N
peak_strain: 0.005717971276
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 3603, shear: 0}
steps: 19297
dt: 3.211915294e-07  # s
dt_critical: 3.568794771e-07  # s
wall_seconds: 10.19611818
setup_seconds: 1.948354777
particle_steps_per_second: 9137390.759
neighbour_rebuilds: 27
stop_reason: post_peak
energy: {boundary_work: 59.81013124, initial: 0, kinetic: 0.07004013692, bonds: 29.28944096, contacts: 1.942845577, damping: 22.26877987, friction: 0.860820665, broken_bonds: 5.40847517, balance_error: 0.0005061205726}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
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
  residual_stress: 16260656.25  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.938043033
  from_cache: false
  bulk_coordination: 7.836026332  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7965104285  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:35:53Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
