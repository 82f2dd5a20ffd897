test: brazilian
config: <calibration>
sigma_t: 11695945.93  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3074551063  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.875  # share within R/2; uniform = 0.25
peak_force: 22964.93613  # N
peak_strain: 0.006224685673
particles: 1204
bonds: 6785
slit_bonds: 4764
coordination_number: 3.357142857
broken_bonds: {tensile: 249, shear: 13}
steps: 48431
dt: 1.867546038e-07  # s
dt_critical: 2.075051154e-07  # s
wall_seconds: 9.119574075
setup_seconds: 0.004096679
particle_steps_per_second: 6394040.283
neighbour_rebuilds: 38
stop_reason: post_peak
energy: {boundary_work: 7.693990128, initial: 0, kinetic: 0.008402594497, bonds: 0.7542638092, contacts: 2.436530625, damping: 1.422696326, friction: 2.720157983, broken_bonds: 0.3414569944, balance_error: -0.001362335521}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.388578342
  mean_overlap: 0.009575515293
  max_overlap: 0.0467618772
  residual_stress: 50177202.48  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:33:49Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
