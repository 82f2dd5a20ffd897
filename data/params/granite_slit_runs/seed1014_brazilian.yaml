test: brazilian
config: <calibration>
sigma_t: 9767545.565  # Pa, 2F/(pi D t)
first_breaks_radius: 0.5193357045  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.4  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.525  # share within R/2; uniform = 0.25
peak_force: 19178.53087  # N
peak_strain: 0.003675848339
particles: 1204
bonds: 6798
slit_bonds: 5443
coordination_number: 2.250830565
broken_bonds: {tensile: 118, shear: 0}
steps: 23053
dt: 1.08219411e-07  # s
dt_critical: 1.2024379e-07  # s
wall_seconds: 7.774056196
setup_seconds: 0.764760561
particle_steps_per_second: 3570312.756
neighbour_rebuilds: 76
stop_reason: post_peak
energy: {boundary_work: 2.239754161, initial: 1.043398521e-28, kinetic: 0.01068892468, bonds: 0.1818856421, contacts: 0.6995589623, damping: 0.380345475, friction: 0.907304068, broken_bonds: 0.05785162245, balance_error: -0.000946294096}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1014
  porosity: 0.3866569969
  mean_overlap: 0.009548119565
  max_overlap: 0.04075230226
  residual_stress: 135234013.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.758259455
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1014_brazilian_curve.csv
  curve_png: seed1014_brazilian_curve.png
  breaks_csv: seed1014_brazilian_breaks.csv
  breaks_png: seed1014_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:30:03Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
