test: ucs
config: <calibration>
E: 1.979386759e+10  # Pa, gauge strain
nu: 0.2096562752
sigma_c: 34125933.33  # Pa
E_platen: 1.802633444e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 67006.11343  # N
peak_strain: 0.00211111199
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 1019, shear: 607}
steps: 10585
dt: 3.234351537e-07  # s
dt_critical: 3.59372393e-07  # s
wall_seconds: 8.112517635
setup_seconds: 0.01767973
particle_steps_per_second: 6299447.631
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 8.019333955, initial: 1.664383034e-27, kinetic: 0.01279278551, bonds: 3.795561454, contacts: 0.68123359, damping: 1.82845726, friction: 1.085586406, broken_bonds: 0.6188332485, balance_error: 0.0003904050979}  # J; balance_error: (sum - work) / work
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
  residual_stress: 15486436.41  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.836026332  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4110152773  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:16:46Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
