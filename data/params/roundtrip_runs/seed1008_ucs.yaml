test: ucs
config: <calibration>
E: 1.945196076e+10  # Pa, gauge strain
nu: 0.2047796951
sigma_c: 35474957.64  # Pa
E_platen: 1.832116211e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 9}
peak_force: 69654.91647  # N
peak_strain: 0.002358734369
particles: 4828
bonds: 17213
coordination_number: 7.130488815
broken_bonds: {tensile: 2853, shear: 94}
steps: 16864
dt: 3.25827205e-07  # s
dt_critical: 3.620302278e-07  # s
wall_seconds: 13.00594706
setup_seconds: 0.01897158
particle_steps_per_second: 6260166.342
neighbour_rebuilds: 14
stop_reason: post_peak
energy: {boundary_work: 9.973402044, initial: 9.363790945e-28, kinetic: 0.03682363309, bonds: 4.097070996, contacts: 0.3867306939, damping: 3.763212416, friction: 0.774562943, broken_bonds: 0.9177850985, balance_error: 0.0002791160781}  # J; balance_error: (sum - work) / work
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
  residual_stress: 17424821.27  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.829484902  # neighbours per sphere within 0.1 x their mean radius, over the 1689 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3278945413  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:44Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
