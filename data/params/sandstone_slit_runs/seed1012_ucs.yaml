test: ucs
config: <calibration>
E: 1.840289466e+10  # Pa, gauge strain
nu: 0.2370188688
sigma_c: 127151358.1  # Pa
E_platen: 1.581633694e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 61}
peak_force: 249661.1079  # N
peak_strain: 0.008683499107
particles: 4828
bonds: 28368
slit_bonds: 19786
coordination_number: 3.555095278
broken_bonds: {tensile: 2432, shear: 662}
steps: 52939
dt: 1.878718612e-07  # s
dt_critical: 2.087465125e-07  # s
wall_seconds: 81.18436515
setup_seconds: 2.225869241
particle_steps_per_second: 3148260.032
neighbour_rebuilds: 166
stop_reason: post_peak
energy: {boundary_work: 143.0557734, initial: 1.789942667e-28, kinetic: 0.1283580321, bonds: 16.59384853, contacts: 57.79916379, damping: 16.56263804, friction: 45.11203854, broken_bonds: 6.716044916, balance_error: -0.001004374353}  # J; balance_error: (sum - work) / work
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
  residual_stress: 1660970.802  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.208978781
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1012_ucs_curve.csv
  curve_png: seed1012_ucs_curve.png
  breaks_csv: seed1012_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:25:27Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
