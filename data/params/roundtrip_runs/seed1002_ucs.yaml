test: ucs
config: <calibration>
E: 1.953438102e+10  # Pa, gauge strain
nu: 0.2104470001
sigma_c: 34964665.09  # Pa
E_platen: 1.789697268e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 12}
peak_force: 68652.95939  # N
peak_strain: 0.002469455826
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 3400, shear: 0}
steps: 19356
dt: 3.236332196e-07  # s
dt_critical: 3.595924662e-07  # s
wall_seconds: 15.81058665
setup_seconds: 0.011532063
particle_steps_per_second: 5910645.193
neighbour_rebuilds: 20
stop_reason: post_peak
energy: {boundary_work: 10.4285883, initial: 1.662346428e-27, kinetic: 0.01935987181, bonds: 5.060522686, contacts: 0.4197370639, damping: 3.912854978, friction: 0.1590245125, broken_bonds: 0.8633220262, balance_error: 0.0005976681719}  # J; balance_error: (sum - work) / work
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
  residual_stress: 15467486.58  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.836026332  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3154423646  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:50:41Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
