test: ucs
config: <calibration>
E: 1.951396086e+10  # Pa, gauge strain
nu: 0.2045048412
sigma_c: 34717311  # Pa
E_platen: 1.828556735e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 68167.28077  # N
peak_strain: 0.002132099481
particles: 4828
bonds: 17213
coordination_number: 7.130488815
broken_bonds: {tensile: 1093, shear: 652}
steps: 10207
dt: 3.253223636e-07  # s
dt_critical: 3.614692928e-07  # s
wall_seconds: 6.588377032
setup_seconds: 0.02160375
particle_steps_per_second: 7479747.404
neighbour_rebuilds: 9
stop_reason: post_peak
energy: {boundary_work: 8.367952842, initial: 9.362154564e-28, kinetic: 0.01730578043, bonds: 3.667134559, contacts: 0.6638503955, damping: 2.072903285, friction: 1.30613708, broken_bonds: 0.6440045094, balance_error: 0.0004042526033}  # J; balance_error: (sum - work) / work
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
  residual_stress: 17421776.17  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.829484902  # neighbours per sphere within 0.1 x their mean radius, over the 1689 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4110152773  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:17:16Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
