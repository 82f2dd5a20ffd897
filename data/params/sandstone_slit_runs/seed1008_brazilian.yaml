test: brazilian
config: <calibration>
sigma_t: 11537902.93  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3159061501  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.7857142857  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4324324324  # share within R/2; uniform = 0.25
peak_force: 22654.61942  # N
peak_strain: 0.009953599893
particles: 1204
bonds: 6785
slit_bonds: 4735
coordination_number: 3.405315615
broken_bonds: {tensile: 221, shear: 19}
steps: 27723
dt: 1.898311671e-07  # s
dt_critical: 2.10923519e-07  # s
wall_seconds: 6.075995986
setup_seconds: 0.630673548
particle_steps_per_second: 5493501.325
neighbour_rebuilds: 17
stop_reason: post_peak
energy: {boundary_work: 8.14764092, initial: 0, kinetic: 0.005791073222, bonds: 0.8163457512, contacts: 2.473108655, damping: 1.683673611, friction: 2.80694805, broken_bonds: 0.3519595047, balance_error: -0.001204554166}  # J; balance_error: (sum - work) / work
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
  residual_stress: 49990359.11  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.628029189
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.595162864  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:34:25Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
