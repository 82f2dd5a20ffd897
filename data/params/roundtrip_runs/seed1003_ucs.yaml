test: ucs
config: <calibration>
E: 1.946153935e+10  # Pa, gauge strain
nu: 0.204133704
sigma_c: 34613338.56  # Pa
E_platen: 1.813513636e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 67963.13135  # N
peak_strain: 0.002157055503
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 1114, shear: 674}
steps: 9829
dt: 3.223947007e-07  # s
dt_critical: 3.582163341e-07  # s
wall_seconds: 7.231635656
setup_seconds: 0.018241251
particle_steps_per_second: 6562057.916
neighbour_rebuilds: 6
stop_reason: post_peak
energy: {boundary_work: 8.137763396, initial: 0, kinetic: 0.02779328422, bonds: 3.516753136, contacts: 0.6734392243, damping: 2.101836507, friction: 1.143703942, broken_bonds: 0.6789022169, balance_error: 0.0005732427969}  # J; balance_error: (sum - work) / work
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
  residual_stress: 15144871.45  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.880685174  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4110152773  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:16:54Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
