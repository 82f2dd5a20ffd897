test: ucs
config: <calibration>
E: 1.893825209e+10  # Pa, gauge strain
nu: 0.2041666879
sigma_c: 35269917.85  # Pa
E_platen: 1.788581502e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 69252.32178  # N
peak_strain: 0.002453577321
particles: 4828
bonds: 16924
coordination_number: 7.010770505
broken_bonds: {tensile: 3234, shear: 101}
steps: 17613
dt: 3.2141642e-07  # s
dt_critical: 3.571293556e-07  # s
wall_seconds: 13.65309669
setup_seconds: 0.019334786
particle_steps_per_second: 6228298.675
neighbour_rebuilds: 12
stop_reason: post_peak
energy: {boundary_work: 10.50100515, initial: 0, kinetic: 0.04645178973, bonds: 3.672619334, contacts: 0.3113460409, damping: 4.65857785, friction: 0.7957721007, broken_bonds: 1.019422215, balance_error: 0.0003032262083}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 4168137.996  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.714537964  # neighbours per sphere within 0.1 x their mean radius, over the 1699 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3278945413  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:25Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
