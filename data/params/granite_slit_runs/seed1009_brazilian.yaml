test: brazilian
config: <calibration>
sigma_t: 11414558.35  # Pa, 2F/(pi D t)
first_breaks_radius: 0.278817368  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6  # share within R/2; uniform = 0.25
peak_force: 22412.43291  # N
peak_strain: 0.003701932771
particles: 1204
bonds: 6740
slit_bonds: 5405
coordination_number: 2.217607973
broken_bonds: {tensile: 133, shear: 3}
steps: 39953
dt: 1.077726298e-07  # s
dt_critical: 1.197473664e-07  # s
wall_seconds: 9.359064814
setup_seconds: 0.630954138
particle_steps_per_second: 5139766.949
neighbour_rebuilds: 11
stop_reason: post_peak
energy: {boundary_work: 3.871398134, initial: 0, kinetic: 0.0006288063788, bonds: 0.1991802823, contacts: 1.302104247, damping: 0.6178148428, friction: 1.672578905, broken_bonds: 0.07583445649, balance_error: -0.0008411935255}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1009
  porosity: 0.3908067964
  mean_overlap: 0.007996410144
  max_overlap: 0.04653473858
  residual_stress: 112271314.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.626175473
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1009_brazilian_curve.csv
  curve_png: seed1009_brazilian_curve.png
  breaks_csv: seed1009_brazilian_breaks.csv
  breaks_png: seed1009_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:22:26Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
