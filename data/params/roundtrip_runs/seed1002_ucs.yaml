test: ucs
config: <calibration>
E: 1.954593773e+10  # Pa, gauge strain
nu: 0.2101393851
sigma_c: 34149602.75  # Pa
E_platen: 1.793368652e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 67052.58823  # N
peak_strain: 0.002176385158
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 1567, shear: 372}
steps: 12811
dt: 3.231572925e-07  # s
dt_critical: 3.590636583e-07  # s
wall_seconds: 6.592129988
setup_seconds: 0.010643421
particle_steps_per_second: 9382628.697
neighbour_rebuilds: 8
stop_reason: post_peak
energy: {boundary_work: 8.246848213, initial: 1.667246447e-27, kinetic: 0.01564984146, bonds: 3.717556315, contacts: 0.5223435948, damping: 2.409150612, friction: 0.7721704384, broken_bonds: 0.8120057171, balance_error: 0.000245949205}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 15513079.35  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.836026332  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3693804491  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:32Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
