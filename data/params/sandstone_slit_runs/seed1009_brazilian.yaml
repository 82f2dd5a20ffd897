test: brazilian
config: <calibration>
sigma_t: 11739721.35  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2177916658  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8125  # share within R/2; uniform = 0.25
peak_force: 23050.88897  # N
peak_strain: 0.006149770455
particles: 1204
bonds: 6740
slit_bonds: 4765
coordination_number: 3.280730897
broken_bonds: {tensile: 166, shear: 8}
steps: 42586
dt: 1.867479538e-07  # s
dt_critical: 2.074977265e-07  # s
wall_seconds: 8.374250515
setup_seconds: 0.004840086
particle_steps_per_second: 6122762.14
neighbour_rebuilds: 14
stop_reason: post_peak
energy: {boundary_work: 5.909034726, initial: 0, kinetic: 0.007466341967, bonds: 0.7387589965, contacts: 1.948001959, damping: 0.9407146166, friction: 2.035037567, broken_bonds: 0.232499365, balance_error: -0.001109467179}  # J; balance_error: (sum - work) / work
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
  residual_stress: 42014250.64  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1009_brazilian_curve.csv
  curve_png: seed1009_brazilian_curve.png
  breaks_csv: seed1009_brazilian_breaks.csv
  breaks_png: seed1009_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:35:55Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
