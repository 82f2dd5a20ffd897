test: ucs
config: <calibration>
E: 1.952636741e+10  # Pa, gauge strain
nu: 0.2043963132
sigma_c: 34485224.68  # Pa
E_platen: 1.836325356e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 9}
peak_force: 67711.58035  # N
peak_strain: 0.002286388012
particles: 4828
bonds: 17213
coordination_number: 7.130488815
broken_bonds: {tensile: 3432, shear: 0}
steps: 18621
dt: 3.255215851e-07  # s
dt_critical: 3.616906501e-07  # s
wall_seconds: 10.50756995
setup_seconds: 0.010363427
particle_steps_per_second: 8555944.753
neighbour_rebuilds: 21
stop_reason: post_peak
energy: {boundary_work: 10.37019793, initial: 9.350698658e-28, kinetic: 0.02255853066, bonds: 4.975014647, contacts: 0.3808979578, damping: 3.897115071, friction: 0.1976390837, broken_bonds: 0.9027124059, balance_error: 0.0005534868068}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.3895395575
  mean_overlap: 0.001314415842
  max_overlap: 0.007156735527
  residual_stress: 17400458.19  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.829484902  # neighbours per sphere within 0.1 x their mean radius, over the 1689 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3154423646  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:51:28Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
