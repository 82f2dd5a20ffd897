test: brazilian
config: <calibration>
sigma_t: 12728424.79  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2486285179  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.7567567568  # share within R/2; uniform = 0.25
peak_force: 24992.20364  # N
peak_strain: 0.006723535393
particles: 1204
bonds: 6753
slit_bonds: 4732
coordination_number: 3.357142857
broken_bonds: {tensile: 289, shear: 25}
steps: 33367
dt: 1.871248968e-07  # s
dt_critical: 2.07916552e-07  # s
wall_seconds: 7.371741595
setup_seconds: 0.005760124
particle_steps_per_second: 5449711.914
neighbour_rebuilds: 96
stop_reason: post_peak
energy: {boundary_work: 11.34556362, initial: 1.349617446e-29, kinetic: 0.04950786063, bonds: 0.8631100687, contacts: 3.464243, damping: 2.487139707, friction: 3.992347553, broken_bonds: 0.4746421362, balance_error: -0.001284492565}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3860261053
  mean_overlap: 0.009470145473
  max_overlap: 0.04451612685
  residual_stress: 50417845.56  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.595162864  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:28:46Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
