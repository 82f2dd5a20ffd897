test: ucs
config: <calibration>
E: 1.894595237e+10  # Pa, gauge strain
nu: 0.233870151
sigma_c: 132992789.6  # Pa
E_platen: 1.624402344e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 33}
peak_force: 261130.7317  # N
peak_strain: 0.009422140549
particles: 4828
bonds: 28644
slit_bonds: 20170
coordination_number: 3.510356255
broken_bonds: {tensile: 2422, shear: 773}
steps: 47262
dt: 1.869645017e-07  # s
dt_critical: 2.077383353e-07  # s
wall_seconds: 66.41214676
setup_seconds: 2.031445273
particle_steps_per_second: 3435831.352
neighbour_rebuilds: 375
stop_reason: post_peak
energy: {boundary_work: 152.5479664, initial: 5.080912739e-29, kinetic: 0.2352786662, bonds: 18.10689936, contacts: 62.06457564, damping: 16.00626145, friction: 48.8169183, broken_bonds: 7.173658391, balance_error: -0.0009464211582}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3856780634
  mean_overlap: 0.002724906962
  max_overlap: 0.01517647575
  residual_stress: 13909783.36  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.023059078
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7975814321  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:30:26Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
