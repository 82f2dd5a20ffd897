test: brazilian
config: <calibration>
sigma_t: 10458131.45  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2751367225  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8333333333  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.3700787402  # share within R/2; uniform = 0.25
peak_force: 20534.49308  # N
peak_strain: 0.009981201816
particles: 1204
bonds: 6741
slit_bonds: 4737
coordination_number: 3.328903654
broken_bonds: {tensile: 195, shear: 14}
steps: 26545
dt: 1.883437561e-07  # s
dt_critical: 2.092708401e-07  # s
wall_seconds: 6.771155452
setup_seconds: 0.661126493
particle_steps_per_second: 4720048.185
neighbour_rebuilds: 20
stop_reason: post_peak
energy: {boundary_work: 7.141615833, initial: 4.136756386e-29, kinetic: 0.01316021436, bonds: 0.6260215372, contacts: 2.157263505, damping: 1.438333289, friction: 2.61087838, broken_bonds: 0.2870179918, balance_error: -0.001251945793}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3909324504
  mean_overlap: 0.008926129616
  max_overlap: 0.04702194965
  residual_stress: 47649019.31  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.65758748
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1004_brazilian_curve.csv
  curve_png: seed1004_brazilian_curve.png
  breaks_csv: seed1004_brazilian_breaks.csv
  breaks_png: seed1004_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:16:43Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
