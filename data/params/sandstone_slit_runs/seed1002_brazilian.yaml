test: brazilian
config: <calibration>
sigma_t: 14106182.8  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3939311545  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6666666667  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5031446541  # share within R/2; uniform = 0.25
peak_force: 27697.42516  # N
peak_strain: 0.009155366858
particles: 1204
bonds: 6796
slit_bonds: 4675
coordination_number: 3.523255814
broken_bonds: {tensile: 304, shear: 28}
steps: 25537
dt: 1.864766285e-07  # s
dt_critical: 2.071962539e-07  # s
wall_seconds: 5.778319972
setup_seconds: 0.600295168
particle_steps_per_second: 5321018.592
neighbour_rebuilds: 17
stop_reason: post_peak
energy: {boundary_work: 9.966725581, initial: 0, kinetic: 0.006595237449, bonds: 1.096118065, contacts: 3.264171318, damping: 1.96225878, friction: 3.123999317, broken_bonds: 0.5025462475, balance_error: -0.001107346212}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3819420795
  mean_overlap: 0.01375776405
  max_overlap: 0.06039988495
  residual_stress: 76018309.21  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.59766519
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.595162864  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:28:44Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
