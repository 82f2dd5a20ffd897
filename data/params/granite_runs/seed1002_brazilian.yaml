test: brazilian
config: <calibration>
sigma_t: 13213429.93  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7633679157  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.05263157895  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5177664975  # share within R/2; uniform = 0.25
peak_force: 25944.509  # N
peak_strain: 0.00274456954
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 482, shear: 0}
steps: 50961
dt: 1.149456782e-07  # s
dt_critical: 1.277174202e-07  # s
wall_seconds: 14.40453652
setup_seconds: 0.003342425
particle_steps_per_second: 4259563.916
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 2.065931049, initial: 0, kinetic: 0.001004240598, bonds: 0.9085125709, contacts: 0.169368358, damping: 0.7405646098, friction: 0.01054518476, broken_bonds: 0.2371346823, balance_error: 0.000580172889}  # J; balance_error: (sum - work) / work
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
  residual_stress: 621846044.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4429888823  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 9ea45d6
  date: 2026-12-15T02:21:16Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
