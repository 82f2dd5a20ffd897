test: ucs
config: <calibration>
E: 1.897114917e+10  # Pa, gauge strain
nu: 0.2038987173
sigma_c: 33946651.41  # Pa
E_platen: 1.79371837e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 66654.09419  # N
peak_strain: 0.002125393417
particles: 4828
bonds: 16924
coordination_number: 7.010770505
broken_bonds: {tensile: 1646, shear: 402}
steps: 12181
dt: 3.211683573e-07  # s
dt_critical: 3.568537304e-07  # s
wall_seconds: 6.244665346
setup_seconds: 0.01017125
particle_steps_per_second: 9417617.237
neighbour_rebuilds: 9
stop_reason: post_peak
energy: {boundary_work: 8.327827054, initial: 0, kinetic: 0.02971872012, bonds: 2.999411963, contacts: 0.4186159517, damping: 3.012771352, friction: 0.985575415, broken_bonds: 0.883842276, balance_error: 0.0002532020725}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 4174579.221  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.714537964  # neighbours per sphere within 0.1 x their mean radius, over the 1699 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3693804491  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:47Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
