test: brazilian
config: <calibration>
sigma_t: 15736650.36  # Pa, 2F/(pi D t)
first_breaks_radius: 0.6596412137  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.2142857143  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6271777003  # share within R/2; uniform = 0.25
peak_force: 30898.84072  # N
peak_strain: 0.00703242816
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 498, shear: 0}
steps: 41077
dt: 1.908172914e-07  # s
dt_critical: 2.120192126e-07  # s
wall_seconds: 10.66182879
setup_seconds: 0.004156453
particle_steps_per_second: 4638670.249
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 6.332769518, initial: 0, kinetic: 0.007261094502, bonds: 2.779987811, contacts: 0.5273520472, damping: 2.21623403, friction: 0.04384795381, broken_bonds: 0.7611224782, balance_error: 0.000479394874}  # J; balance_error: (sum - work) / work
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
  residual_stress: 212876073.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8017719619  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: b8e176d
  date: 2026-12-15T02:35:00Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
