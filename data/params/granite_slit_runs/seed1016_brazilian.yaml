test: brazilian
config: <calibration>
sigma_t: 11421764.89  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2720810889  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8888888889  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5473684211  # share within R/2; uniform = 0.25
peak_force: 22426.58292  # N
peak_strain: 0.004727846909
particles: 1204
bonds: 6760
slit_bonds: 5459
coordination_number: 2.161129568
broken_bonds: {tensile: 130, shear: 0}
steps: 35077
dt: 1.102718562e-07  # s
dt_critical: 1.225242847e-07  # s
wall_seconds: 8.575660764
setup_seconds: 0.670595835
particle_steps_per_second: 4924717.659
neighbour_rebuilds: 10
stop_reason: post_peak
energy: {boundary_work: 3.439326012, initial: 1.916446262e-29, kinetic: 0.002347472094, bonds: 0.186311514, contacts: 1.101654921, damping: 0.5250804588, friction: 1.559797467, broken_bonds: 0.06072386734, balance_error: -0.0009915642332}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1016
  porosity: 0.385873254
  mean_overlap: 0.01098337502
  max_overlap: 0.05204041823
  residual_stress: 157465170.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.666440037
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1016_brazilian_curve.csv
  curve_png: seed1016_brazilian_curve.png
  breaks_csv: seed1016_brazilian_breaks.csv
  breaks_png: seed1016_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:32:53Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
