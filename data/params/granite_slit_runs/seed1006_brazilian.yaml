test: brazilian
config: <calibration>
sigma_t: 9011161.766  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3282693389  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.5  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4852941176  # share within R/2; uniform = 0.25
peak_force: 17693.37475  # N
peak_strain: 0.003225557582
particles: 1204
bonds: 6751
slit_bonds: 5357
coordination_number: 2.315614618
broken_bonds: {tensile: 138, shear: 0}
steps: 28861
dt: 1.10119903e-07  # s
dt_critical: 1.223554478e-07  # s
wall_seconds: 6.930330388
setup_seconds: 0.654552027
particle_steps_per_second: 5013995.301
neighbour_rebuilds: 6
stop_reason: post_peak
energy: {boundary_work: 2.733998425, initial: 1.44798162e-28, kinetic: 0.001352893162, bonds: 0.1725358342, contacts: 0.764246179, damping: 0.5115562195, friction: 1.266422913, broken_bonds: 0.06012173124, balance_error: 0.01544892817}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3938474872
  mean_overlap: 0.006849583576
  max_overlap: 0.03303617497
  residual_stress: 92810410.24  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.65038598
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1006_brazilian_curve.csv
  curve_png: seed1006_brazilian_curve.png
  breaks_csv: seed1006_brazilian_breaks.csv
  breaks_png: seed1006_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:17:42Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
