test: brazilian
config: <calibration>
sigma_t: 10406244.58  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2660345811  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8461538462  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.3664122137  # share within R/2; uniform = 0.25
peak_force: 20432.61345  # N
peak_strain: 0.009984161656
particles: 1204
bonds: 6741
slit_bonds: 4737
coordination_number: 3.328903654
broken_bonds: {tensile: 196, shear: 15}
steps: 25705
dt: 1.885832172e-07  # s
dt_critical: 2.09536908e-07  # s
wall_seconds: 6.575902708
setup_seconds: 0.004573965
particle_steps_per_second: 4706398.707
neighbour_rebuilds: 19
stop_reason: post_peak
energy: {boundary_work: 7.021165978, initial: 4.141962929e-29, kinetic: 0.01551785269, bonds: 0.6081724378, contacts: 1.981491728, damping: 1.490140746, friction: 2.621066011, broken_bonds: 0.2949725906, balance_error: -0.001396436508}  # J; balance_error: (sum - work) / work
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
  residual_stress: 47708990.61  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1004_brazilian_curve.csv
  curve_png: seed1004_brazilian_curve.png
  breaks_csv: seed1004_brazilian_breaks.csv
  breaks_png: seed1004_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:28:46Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
