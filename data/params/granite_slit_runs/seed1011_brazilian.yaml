test: brazilian
config: <calibration>
sigma_t: 9505327.912  # Pa, 2F/(pi D t)
first_breaks_radius: 0.39176321  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.7142857143  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.6578947368  # share within R/2; uniform = 0.25
peak_force: 18663.66771  # N
peak_strain: 0.00444829251
particles: 1204
bonds: 6738
slit_bonds: 5376
coordination_number: 2.262458472
broken_bonds: {tensile: 162, shear: 3}
steps: 50176
dt: 1.086837728e-07  # s
dt_critical: 1.207597476e-07  # s
wall_seconds: 12.06397697
setup_seconds: 0.64502748
particle_steps_per_second: 5007627.598
neighbour_rebuilds: 12
stop_reason: post_peak
energy: {boundary_work: 3.334217223, initial: 7.665785049e-29, kinetic: 0.001622933876, bonds: 0.2096623695, contacts: 0.8759943589, damping: 0.5602207217, friction: 1.603336468, broken_bonds: 0.08011790963, balance_error: -0.0009784789271}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1011
  porosity: 0.3892488541
  mean_overlap: 0.008639733177
  max_overlap: 0.05257199656
  residual_stress: 122929083  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.64113268
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1011_brazilian_curve.csv
  curve_png: seed1011_brazilian_curve.png
  breaks_csv: seed1011_brazilian_breaks.csv
  breaks_png: seed1011_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:24:59Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
