test: brazilian
config: <calibration>
sigma_t: 10405065.12  # Pa, 2F/(pi D t)
first_breaks_radius: 0.283656561  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8181818182  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4778761062  # share within R/2; uniform = 0.25
peak_force: 20430.29759  # N
peak_strain: 0.008799484137
particles: 1204
bonds: 6741
slit_bonds: 4737
coordination_number: 3.328903654
broken_bonds: {tensile: 162, shear: 9}
steps: 41335
dt: 1.886326352e-07  # s
dt_critical: 2.095918169e-07  # s
wall_seconds: 7.832922822
setup_seconds: 0.004644122
particle_steps_per_second: 6353610.412
neighbour_rebuilds: 25
stop_reason: post_peak
energy: {boundary_work: 5.755508502, initial: 4.143671267e-29, kinetic: 0.007821807197, bonds: 0.6069412425, contacts: 1.799725018, damping: 1.107555172, friction: 1.988569939, broken_bonds: 0.237787193, balance_error: -0.001235013388}  # J; balance_error: (sum - work) / work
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
  residual_stress: 47728668.02  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1004_brazilian_curve.csv
  curve_png: seed1004_brazilian_curve.png
  breaks_csv: seed1004_brazilian_breaks.csv
  breaks_png: seed1004_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:29:02Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
