test: ucs
config: <calibration>
E: 5.081290978e+10  # Pa, gauge strain
nu: 0.2532969304
sigma_c: 65662848.75  # Pa
E_platen: 4.572412368e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 10}
peak_force: 128928.702  # N
peak_strain: 0.002277720857
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 4266, shear: 0}
steps: 24109
dt: 1.975631294e-07  # s
dt_critical: 2.195145882e-07  # s
wall_seconds: 12.73918139
setup_seconds: 0.010866592
particle_steps_per_second: 9137027.602
neighbour_rebuilds: 22
stop_reason: post_peak
energy: {boundary_work: 21.19608007, initial: 0, kinetic: 0.03766456732, bonds: 8.759305822, contacts: 0.4708904385, damping: 9.499388715, friction: 0.3043075114, broken_bonds: 2.134608421, balance_error: 0.0004758146338}  # J; balance_error: (sum - work) / work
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
  residual_stress: 47659305.08  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.836026332  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4310063313  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d03da20
  date: 2026-12-24T15:31:31Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
