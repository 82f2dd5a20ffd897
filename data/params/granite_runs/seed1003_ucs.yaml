test: ucs
config: <calibration>
E: 5.058799249e+10  # Pa, gauge strain
nu: 0.2471911156
sigma_c: 66407546.79  # Pa
E_platen: 4.652449333e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 130390.9132  # N
peak_strain: 0.002072731577
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 4414, shear: 0}
steps: 22639
dt: 1.967796374e-07  # s
dt_critical: 2.186440415e-07  # s
wall_seconds: 6.415144217
setup_seconds: 0.019609224
particle_steps_per_second: 17037978.93
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 20.40615878, initial: 0, kinetic: 0.01547179181, bonds: 9.454731025, contacts: 0.5024762574, damping: 8.110692637, friction: 0.2881381968, broken_bonds: 2.044408794, balance_error: 0.0004782830023}  # J; balance_error: (sum - work) / work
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
  residual_stress: 46608143.41  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.880685174  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4310063313  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d03da20
  date: 2026-12-24T15:31:41Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
