test: ucs
config: <calibration>
E: 2.015940166e+10  # Pa, gauge strain
nu: 0.2076562238
sigma_c: 34205898.17  # Pa
E_platen: 1.789487999e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 67163.12402  # N
peak_strain: 0.002188092316
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 1333, shear: 403}
steps: 11166
dt: 3.266891912e-07  # s
dt_critical: 3.629879902e-07  # s
wall_seconds: 5.629766566
setup_seconds: 0.010910776
particle_steps_per_second: 9575787.445
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 7.979539153, initial: 1.02926949e-27, kinetic: 0.03144633716, bonds: 2.991574027, contacts: 0.5630795641, damping: 2.608806517, friction: 0.9950735959, broken_bonds: 0.7914778322, balance_error: 0.0002404550595}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3875792517
  mean_overlap: 0.002107733774
  max_overlap: 0.01260227749
  residual_stress: 28433011.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.887895051  # neighbours per sphere within 0.1 x their mean radius, over the 1677 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3693804491  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:31Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
