test: brazilian
config: <calibration>
sigma_t: 11670616.47  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3990180237  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.7368421053  # share within R/2; uniform = 0.25
peak_force: 22915.20185  # N
peak_strain: 0.006698269461
particles: 1204
bonds: 6752
slit_bonds: 4786
coordination_number: 3.265780731
broken_bonds: {tensile: 222, shear: 21}
steps: 50326
dt: 1.890326232e-07  # s
dt_critical: 2.10036248e-07  # s
wall_seconds: 9.498530597
setup_seconds: 0.008031069
particle_steps_per_second: 6379145.004
neighbour_rebuilds: 12
stop_reason: post_peak
energy: {boundary_work: 7.728416555, initial: 1.274975775e-29, kinetic: 0.00355964268, bonds: 0.813092316, contacts: 2.36283798, damping: 1.228311657, friction: 2.940745501, broken_bonds: 0.3698412346, balance_error: -0.001297577951}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1010
  porosity: 0.3948043094
  mean_overlap: 0.006333241347
  max_overlap: 0.03118204954
  residual_stress: 32394903.93  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1010_brazilian_curve.csv
  curve_png: seed1010_brazilian_curve.png
  breaks_csv: seed1010_brazilian_breaks.csv
  breaks_png: seed1010_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:36:11Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
