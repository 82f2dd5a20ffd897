test: ucs
config: <calibration>
E: 4.925475126e+10  # Pa, gauge strain
nu: 0.2632029824
sigma_c: 145305668.5  # Pa
E_platen: 4.221288937e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 17}
peak_force: 285307.0129  # N
peak_strain: 0.004054909055
particles: 4828
bonds: 28368
slit_bonds: 22638
coordination_number: 2.373653687
broken_bonds: {tensile: 1996, shear: 151}
steps: 58881
dt: 1.064921169e-07  # s
dt_critical: 1.183245743e-07  # s
wall_seconds: 109.0258883
setup_seconds: 3.106778392
particle_steps_per_second: 2607430.882
neighbour_rebuilds: 172
stop_reason: post_peak
energy: {boundary_work: 73.48268745, initial: 4.791115656e-28, kinetic: 0.07581397661, bonds: 6.345550029, contacts: 29.06154855, damping: 6.499469931, friction: 29.7113182, broken_bonds: 1.723376294, balance_error: -0.0008928698545}  # J; balance_error: (sum - work) / work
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
  residual_stress: 4445898.385  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 3.087489071
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1012_ucs_curve.csv
  curve_png: seed1012_ucs_curve.png
  breaks_csv: seed1012_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:26:35Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
