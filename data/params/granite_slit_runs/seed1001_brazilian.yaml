test: brazilian
config: <calibration>
sigma_t: 9184806.956  # Pa, 2F/(pi D t)
first_breaks_radius: 0.4300356699  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5555555556  # share within R/2; uniform = 0.25
peak_force: 18034.32629  # N
peak_strain: 0.003150161827
particles: 1204
bonds: 6753
slit_bonds: 5430
coordination_number: 2.197674419
broken_bonds: {tensile: 170, shear: 1}
steps: 41315
dt: 1.076762455e-07  # s
dt_critical: 1.196402728e-07  # s
wall_seconds: 9.892305615
setup_seconds: 0.004507939
particle_steps_per_second: 5028479.905
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 3.703281278, initial: 3.619954051e-29, kinetic: 0.005341016781, bonds: 0.1735423703, contacts: 0.8698073209, damping: 0.6512245089, friction: 1.918906232, broken_bonds: 0.08116986007, balance_error: -0.0008883930413}  # J; balance_error: (sum - work) / work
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
  residual_stress: 135231124  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:11:15Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
