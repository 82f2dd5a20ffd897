test: brazilian
config: <calibration>
sigma_t: 13481942.28  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7084119471  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.1111111111  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5071942446  # share within R/2; uniform = 0.25
peak_force: 26471.73177  # N
peak_strain: 0.00320700189
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 491, shear: 0}
steps: 15553
dt: 1.984390092e-07  # s
dt_critical: 2.20487788e-07  # s
wall_seconds: 2.352829455
setup_seconds: 0.56983881
particle_steps_per_second: 7958847.999
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 2.198242511, initial: 8.47712933e-29, kinetic: 0.003336698608, bonds: 0.9538481959, contacts: 0.1800884137, damping: 0.8137334102, friction: 0.009968052774, broken_bonds: 0.2384820411, balance_error: 0.0005523964221}  # J; balance_error: (sum - work) / work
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
  residual_stress: 273681880.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.567019406
  from_cache: false
  bulk_coordination: 7.901408451  # neighbours per sphere within 0.1 x their mean radius, over the 142 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8721086011  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:12:18Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
