test: ucs
config: <calibration>
E: 1.964194928e+10  # Pa, gauge strain
nu: 0.20708224
sigma_c: 33689845.59  # Pa
E_platen: 1.835862074e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 66149.85714  # N
peak_strain: 0.002095609638
particles: 4828
bonds: 17160
coordination_number: 7.108533554
broken_bonds: {tensile: 1421, shear: 402}
steps: 11971
dt: 3.171116837e-07  # s
dt_critical: 3.523463152e-07  # s
wall_seconds: 6.043237104
setup_seconds: 0.010099353
particle_steps_per_second: 9563746.549
neighbour_rebuilds: 14
stop_reason: post_peak
energy: {boundary_work: 7.758828175, initial: 0, kinetic: 0.01772523494, bonds: 3.609006587, contacts: 0.4901177387, damping: 2.182051637, friction: 0.6526428003, broken_bonds: 0.8109692348, balance_error: 0.0004749504007}  # J; balance_error: (sum - work) / work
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
  residual_stress: 12616232.46  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.835427887  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3693804491  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:50Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
