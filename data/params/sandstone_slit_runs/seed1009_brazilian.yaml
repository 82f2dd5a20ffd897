test: brazilian
config: <calibration>
sigma_t: 12729026.01  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3118640543  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8666666667  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5063291139  # share within R/2; uniform = 0.25
peak_force: 24993.38413  # N
peak_strain: 0.009900202076
particles: 1204
bonds: 6740
slit_bonds: 4765
coordination_number: 3.280730897
broken_bonds: {tensile: 201, shear: 17}
steps: 27711
dt: 1.86461961e-07  # s
dt_critical: 2.071799566e-07  # s
wall_seconds: 7.280382801
setup_seconds: 0.655084742
particle_steps_per_second: 4582732.105
neighbour_rebuilds: 14
stop_reason: post_peak
energy: {boundary_work: 7.981038107, initial: 0, kinetic: 0.01239621947, bonds: 0.8018096196, contacts: 2.681941816, damping: 1.438656913, friction: 2.735264593, broken_bonds: 0.3013424639, balance_error: -0.001206169219}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1009
  porosity: 0.3908067964
  mean_overlap: 0.007996410144
  max_overlap: 0.04653473858
  residual_stress: 41944138.05  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.650204574
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1009_brazilian_curve.csv
  curve_png: seed1009_brazilian_curve.png
  breaks_csv: seed1009_brazilian_breaks.csv
  breaks_png: seed1009_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:23:00Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
