test: ucs
config: <calibration>
E: 1.886313153e+10  # Pa, gauge strain
nu: 0.2334008686
sigma_c: 79777226.96  # Pa
E_platen: 1.744923371e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 25}
peak_force: 156642.2188  # N
peak_strain: 0.005788322624
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 3706, shear: 0}
steps: 19585
dt: 3.20540578e-07  # s
dt_critical: 3.561561977e-07  # s
wall_seconds: 9.925584368
setup_seconds: 0.015273598
particle_steps_per_second: 9526530.277
neighbour_rebuilds: 29
stop_reason: post_peak
energy: {boundary_work: 65.20788907, initial: 0, kinetic: 0.0743937424, bonds: 31.57668672, contacts: 2.060185947, damping: 24.44166203, friction: 0.9642727006, broken_bonds: 6.129116286, balance_error: 0.000589320626}  # J; balance_error: (sum - work) / work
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
  residual_stress: 16270901.64  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.836026332  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8256253386  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:46:00Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
