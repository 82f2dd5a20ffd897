test: ucs
config: <calibration>
E: 1.865885852e+10  # Pa, gauge strain
nu: 0.2271375787
sigma_c: 80140802.72  # Pa
E_platen: 1.764012811e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 19}
peak_force: 157356.0982  # N
peak_strain: 0.005771791004
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 3870, shear: 0}
steps: 19201
dt: 3.195789252e-07  # s
dt_critical: 3.550876947e-07  # s
wall_seconds: 7.672744443
setup_seconds: 0.012245401
particle_steps_per_second: 12082042.96
neighbour_rebuilds: 33
stop_reason: post_peak
energy: {boundary_work: 67.03187138, initial: 0, kinetic: 0.05890395228, bonds: 32.23097015, contacts: 2.034333184, damping: 25.56849376, friction: 1.018666477, broken_bonds: 6.15553708, balance_error: 0.0005226353317}  # J; balance_error: (sum - work) / work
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
  residual_stress: 15912034.72  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.880685174  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8256253386  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:46:10Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
