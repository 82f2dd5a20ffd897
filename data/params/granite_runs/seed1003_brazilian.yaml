test: brazilian
config: <calibration>
sigma_t: 13616374.23  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7175853749  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.07692307692  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4827586207  # share within R/2; uniform = 0.25
peak_force: 26735.68827  # N
peak_strain: 0.003223896996
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 437, shear: 0}
steps: 48101
dt: 1.172879901e-07  # s
dt_critical: 1.30319989e-07  # s
wall_seconds: 10.72314346
setup_seconds: 0.004727443
particle_steps_per_second: 5400804.737
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 2.003565263, initial: 8.442475031e-29, kinetic: 0.003333082965, bonds: 0.877891557, contacts: 0.1819458505, damping: 0.720630274, friction: 0.003540753683, broken_bonds: 0.2169977996, balance_error: 0.0003863386202}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 272563075.8  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4429888823  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 9ea45d6
  date: 2026-12-15T02:22:21Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
