test: brazilian
config: <calibration>
sigma_t: 9903516.393  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2586617742  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8  # share within R/2; uniform = 0.25
peak_force: 19445.50896  # N
peak_strain: 0.005608917155
particles: 1204
bonds: 6717
slit_bonds: 4698
coordination_number: 3.353820598
broken_bonds: {tensile: 191, shear: 7}
steps: 20297
dt: 1.857915411e-07  # s
dt_critical: 2.064350456e-07  # s
wall_seconds: 5.165396398
setup_seconds: 0.599055353
particle_steps_per_second: 4731018.903
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 4.873610615, initial: 6.364240594e-30, kinetic: 0.003204071734, bonds: 0.6029572596, contacts: 1.642443945, damping: 0.8875428516, friction: 1.484105105, broken_bonds: 0.2475286441, balance_error: -0.001195979321}  # J; balance_error: (sum - work) / work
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
  residual_stress: 20235753.79  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.594669557
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1015_brazilian_curve.csv
  curve_png: seed1015_brazilian_curve.png
  breaks_csv: seed1015_brazilian_breaks.csv
  breaks_png: seed1015_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:29:08Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
