test: ucs
config: <calibration>
E: 1.969247883e+10  # Pa, gauge strain
nu: 0.2065305802
sigma_c: 34395547.23  # Pa
E_platen: 1.836376259e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 67535.49908  # N
peak_strain: 0.002098229514
particles: 4828
bonds: 17160
coordination_number: 7.108533554
broken_bonds: {tensile: 1169, shear: 724}
steps: 10207
dt: 3.173843467e-07  # s
dt_critical: 3.526492741e-07  # s
wall_seconds: 5.024750668
setup_seconds: 0.010325626
particle_steps_per_second: 9807331.598
neighbour_rebuilds: 6
stop_reason: post_peak
energy: {boundary_work: 7.95706865, initial: 0, kinetic: 0.01694013324, bonds: 3.18134206, contacts: 0.6364505168, damping: 2.204064061, friction: 1.198908271, broken_bonds: 0.7229800163, balance_error: 0.0004544900357}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3896777258
  mean_overlap: 0.0009940607708
  max_overlap: 0.005086073735
  residual_stress: 12594564.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.835427887  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4110152773  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:17:06Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
