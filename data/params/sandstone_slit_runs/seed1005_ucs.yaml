test: ucs
config: <calibration>
E: 1.844289521e+10  # Pa, gauge strain
nu: 0.2310306845
sigma_c: 127066031.8  # Pa
E_platen: 1.573791498e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 33}
peak_force: 249493.57  # N
peak_strain: 0.009023438638
particles: 4828
bonds: 28351
slit_bonds: 19701
coordination_number: 3.583264292
broken_bonds: {tensile: 2253, shear: 679}
steps: 45969
dt: 1.88234948e-07  # s
dt_critical: 2.091499422e-07  # s
wall_seconds: 63.87313036
setup_seconds: 1.79073543
particle_steps_per_second: 3474674.417
neighbour_rebuilds: 227
stop_reason: post_peak
energy: {boundary_work: 138.407385, initial: 0, kinetic: 0.1311446889, bonds: 16.00206056, contacts: 56.49965108, damping: 16.53212414, friction: 42.67775443, broken_bonds: 6.425401912, balance_error: -0.00100607495}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 1558442.315  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.78247268
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7975814321  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:32:14Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
