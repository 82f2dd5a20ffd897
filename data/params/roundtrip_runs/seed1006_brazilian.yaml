test: brazilian
config: <calibration>
sigma_t: 7409504.298  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7655836257  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4375  # share within R/2; uniform = 0.25
peak_force: 14548.52767  # N
peak_strain: 0.003143814855
particles: 1204
bonds: 4152
coordination_number: 6.897009967
broken_bonds: {tensile: 259, shear: 54}
steps: 13201
dt: 1.960452694e-07  # s
dt_critical: 2.178280771e-07  # s
wall_seconds: 1.60297707
setup_seconds: 0.002042944
particle_steps_per_second: 9915303.405
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.069362038, initial: 0, kinetic: 0.005123670517, bonds: 0.4092308587, contacts: 0.1344130103, damping: 0.3283950244, friction: 0.06478123176, broken_bonds: 0.1277743729, balance_error: 0.0003330305368}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3938474872
  mean_overlap: 0.006849583576
  max_overlap: 0.03303617497
  residual_stress: 92704403.08  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7723666414  # 1/s
files:
  curve_csv: seed1006_brazilian_curve.csv
  curve_png: seed1006_brazilian_curve.png
  breaks_csv: seed1006_brazilian_breaks.csv
  breaks_png: seed1006_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:33Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
