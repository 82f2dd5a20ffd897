test: brazilian
config: <calibration>
sigma_t: 9978013.258  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2586569977  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8  # share within R/2; uniform = 0.25
peak_force: 19591.78322  # N
peak_strain: 0.005624880331
particles: 1204
bonds: 6717
slit_bonds: 4698
coordination_number: 3.353820598
broken_bonds: {tensile: 201, shear: 6}
steps: 21506
dt: 1.860277573e-07  # s
dt_critical: 2.066975081e-07  # s
wall_seconds: 5.316591762
setup_seconds: 0.00379961
particle_steps_per_second: 4870267.487
neighbour_rebuilds: 6
stop_reason: post_peak
energy: {boundary_work: 5.212935419, initial: 6.37225066e-30, kinetic: 0.004542471988, bonds: 0.6554416209, contacts: 1.715768623, damping: 0.9290845527, friction: 1.640031733, broken_bonds: 0.2610835463, balance_error: -0.001339527656}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1015
  porosity: 0.3995078994
  mean_overlap: 0.004103213297
  max_overlap: 0.0186133612
  residual_stress: 20261222.61  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1015_brazilian_curve.csv
  curve_png: seed1015_brazilian_curve.png
  breaks_csv: seed1015_brazilian_breaks.csv
  breaks_png: seed1015_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:39:45Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
