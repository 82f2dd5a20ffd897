test: brazilian
config: <calibration>
sigma_t: 13811458.1  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2695546824  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6896551724  # share within R/2; uniform = 0.25
peak_force: 27118.73456  # N
peak_strain: 0.007506293077
particles: 1204
bonds: 6796
slit_bonds: 4713
coordination_number: 3.46013289
broken_bonds: {tensile: 257, shear: 13}
steps: 45865
dt: 1.859345557e-07  # s
dt_critical: 2.065939508e-07  # s
wall_seconds: 8.862751111
setup_seconds: 0.004367656
particle_steps_per_second: 6230735.728
neighbour_rebuilds: 8
stop_reason: post_peak
energy: {boundary_work: 7.716982334, initial: 0, kinetic: 0.005453024783, bonds: 0.9558425137, contacts: 2.694728456, damping: 1.182377316, friction: 2.504738119, broken_bonds: 0.3658629478, balance_error: -0.001034077357}  # J; balance_error: (sum - work) / work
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
  residual_stress: 76302434.34  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:26:36Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
