test: ucs
config: <calibration>
E: 1.840077562e+10  # Pa, gauge strain
nu: 0.2379900365
sigma_c: 127050481.7  # Pa
E_platen: 1.581741543e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 60}
peak_force: 249463.0374  # N
peak_strain: 0.00869555069
particles: 4828
bonds: 28368
slit_bonds: 19786
coordination_number: 3.555095278
broken_bonds: {tensile: 2399, shear: 678}
steps: 52498
dt: 1.881107223e-07  # s
dt_critical: 2.090119137e-07  # s
wall_seconds: 74.79869912
setup_seconds: 0.011821713
particle_steps_per_second: 3388566.205
neighbour_rebuilds: 148
stop_reason: post_peak
energy: {boundary_work: 143.2610643, initial: 1.792195498e-28, kinetic: 0.1352751763, bonds: 16.06948963, contacts: 56.57629177, damping: 17.58198237, friction: 46.03569347, broken_bonds: 6.707621847, balance_error: -0.001079917139}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1012
  porosity: 0.3936115088
  mean_overlap: 0.0003498716113
  max_overlap: 0.001883278329
  residual_stress: 1663061.308  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1012_ucs_curve.csv
  curve_png: seed1012_ucs_curve.png
  breaks_csv: seed1012_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:36:24Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
