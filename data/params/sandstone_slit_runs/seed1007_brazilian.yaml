test: brazilian
config: <calibration>
sigma_t: 13455199.74  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2779105302  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8636363636  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4605263158  # share within R/2; uniform = 0.25
peak_force: 26419.2229  # N
peak_strain: 0.01188408174
particles: 1204
bonds: 6739
slit_bonds: 4726
coordination_number: 3.343853821
broken_bonds: {tensile: 272, shear: 23}
steps: 64409
dt: 1.879964005e-07  # s
dt_critical: 2.088848894e-07  # s
wall_seconds: 12.02115128
setup_seconds: 0.004351444
particle_steps_per_second: 6450999.091
neighbour_rebuilds: 15
stop_reason: post_peak
energy: {boundary_work: 10.27024934, initial: 0, kinetic: 0.00286023045, bonds: 1.118962053, contacts: 3.222901829, damping: 1.560757443, friction: 3.925470244, broken_bonds: 0.4285504959, balance_error: -0.001046424532}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3940108307
  mean_overlap: 0.00617933747
  max_overlap: 0.0282075697
  residual_stress: 31650836.08  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1007_brazilian_curve.csv
  curve_png: seed1007_brazilian_curve.png
  breaks_csv: seed1007_brazilian_breaks.csv
  breaks_png: seed1007_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:33:41Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
