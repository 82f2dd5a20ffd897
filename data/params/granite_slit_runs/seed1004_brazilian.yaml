test: brazilian
config: <calibration>
sigma_t: 10415345.66  # Pa, 2F/(pi D t)
first_breaks_radius: 0.4604011486  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.5  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4854368932  # share within R/2; uniform = 0.25
peak_force: 20450.48337  # N
peak_strain: 0.005055116036
particles: 1204
bonds: 6741
slit_bonds: 5416
coordination_number: 2.200996678
broken_bonds: {tensile: 140, shear: 1}
steps: 35551
dt: 1.088602833e-07  # s
dt_critical: 1.209558703e-07  # s
wall_seconds: 9.018712764
setup_seconds: 0.697360477
particle_steps_per_second: 4746065.777
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 3.060184674, initial: 1.107280063e-28, kinetic: 0.004844371927, bonds: 0.1720458852, contacts: 0.9548208617, damping: 0.4355096409, friction: 1.423686293, broken_bonds: 0.06603023703, balance_error: -0.001061172882}  # J; balance_error: (sum - work) / work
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
  residual_stress: 127541494.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.692955345
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1004_brazilian_curve.csv
  curve_png: seed1004_brazilian_curve.png
  breaks_csv: seed1004_brazilian_breaks.csv
  breaks_png: seed1004_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:14:41Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
