test: brazilian
config: <calibration>
sigma_t: 6276118.557  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7687751686  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.1392405063  # share within R/2; uniform = 0.25
peak_force: 12323.12997  # N
peak_strain: 0.003424233039
particles: 1204
bonds: 4184
coordination_number: 6.950166113
broken_bonds: {tensile: 286, shear: 84}
steps: 18976
dt: 1.961072076e-07  # s
dt_critical: 2.178968973e-07  # s
wall_seconds: 2.291410301
setup_seconds: 0.002456067
particle_steps_per_second: 9970760.797
neighbour_rebuilds: 9
stop_reason: post_peak
energy: {boundary_work: 1.313848916, initial: 0, kinetic: 0.005873661298, bonds: 0.3126219781, contacts: 0.175496918, damping: 0.4650135981, friction: 0.1872704337, broken_bonds: 0.167684304, balance_error: 8.522871275e-05}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.388578342
  mean_overlap: 0.009575515293
  max_overlap: 0.0467618772
  residual_stress: 133931366.6  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7723666414  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:45Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
