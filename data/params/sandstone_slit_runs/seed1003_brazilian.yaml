test: brazilian
config: <calibration>
sigma_t: 12805138.24  # Pa, 2F/(pi D t)
first_breaks_radius: 0.390153947  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4782608696  # share within R/2; uniform = 0.25
peak_force: 25142.83013  # N
peak_strain: 0.01140015747
particles: 1204
bonds: 6738
slit_bonds: 4707
coordination_number: 3.373754153
broken_bonds: {tensile: 284, shear: 33}
steps: 61489
dt: 1.85586534e-07  # s
dt_critical: 2.062072601e-07  # s
wall_seconds: 11.71418666
setup_seconds: 0.003737756
particle_steps_per_second: 6319922.856
neighbour_rebuilds: 67
stop_reason: post_peak
energy: {boundary_work: 9.854628895, initial: 1.035917817e-29, kinetic: 0.003591571646, bonds: 0.7933943782, contacts: 2.946999448, damping: 1.59483305, friction: 4.002089764, broken_bonds: 0.5027262139, balance_error: -0.001115665398}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 33444333.02  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:29:12Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
