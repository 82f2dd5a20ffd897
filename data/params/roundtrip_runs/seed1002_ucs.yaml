test: ucs
config: <calibration>
E: 1.997282096e+10  # Pa, gauge strain
nu: 0.2070208743
sigma_c: 35004330.95  # Pa
E_platen: 1.815116877e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 68730.84311  # N
peak_strain: 0.002121927642
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 1067, shear: 638}
steps: 17329
dt: 1.906714299e-07  # s
dt_critical: 2.118571444e-07  # s
wall_seconds: 14.07597556
setup_seconds: 0.008714076
particle_steps_per_second: 5943773.606
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 8.528293153, initial: 1.671734522e-27, kinetic: 0.01800474876, bonds: 3.385563935, contacts: 0.6230545592, damping: 2.525695762, friction: 1.078422557, broken_bonds: 0.8987381944, balance_error: 0.0001391372656}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 15554839.15  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4306777518  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: a650db6
  date: 2026-12-15T06:44:42Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
