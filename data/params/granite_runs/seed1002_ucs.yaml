test: ucs
config: <calibration>
E: 5.003643004e+10  # Pa, gauge strain
nu: 0.2535160442
sigma_c: 66452767.93  # Pa
E_platen: 4.532782099e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 10}
peak_force: 130479.7047  # N
peak_strain: 0.00242714545
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 4482, shear: 0}
steps: 24481
dt: 1.977515441e-07  # s
dt_critical: 2.197239379e-07  # s
wall_seconds: 12.4412129
setup_seconds: 1.876636909
particle_steps_per_second: 9500220.672
neighbour_rebuilds: 16
stop_reason: post_peak
energy: {boundary_work: 22.25404305, initial: 0, kinetic: 0.03415908057, bonds: 9.666604993, contacts: 0.518355889, damping: 9.441939577, friction: 0.336995161, broken_bonds: 2.265950973, balance_error: 0.0004476769597}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 47568530.23  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.866545255
  from_cache: false
  bulk_coordination: 7.836026332  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4360543006  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:11:59Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
