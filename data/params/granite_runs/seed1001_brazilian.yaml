test: brazilian
config: <calibration>
sigma_t: 13473389  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7206202683  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.06666666667  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5263157895  # share within R/2; uniform = 0.25
peak_force: 26454.93744  # N
peak_strain: 0.003898016596
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 683, shear: 0}
steps: 58672
dt: 1.182518325e-07  # s
dt_critical: 1.31390925e-07  # s
wall_seconds: 11.98644315
setup_seconds: 0.004316136
particle_steps_per_second: 5893415.347
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 2.901803237, initial: 1.104015966e-28, kinetic: 0.004237578703, bonds: 0.9980207137, contacts: 0.154700362, damping: 1.373554317, friction: 0.01454699161, broken_bonds: 0.3584010325, balance_error: 0.0005712854338}  # J; balance_error: (sum - work) / work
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
  residual_stress: 412428770.8  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4429888823  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 9ea45d6
  date: 2026-12-15T02:21:13Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
