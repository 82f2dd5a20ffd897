test: brazilian
config: <calibration>
sigma_t: 9816329.462  # Pa, 2F/(pi D t)
first_breaks_radius: 0.4164754932  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.5  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.7230769231  # share within R/2; uniform = 0.25
peak_force: 19274.31783  # N
peak_strain: 0.007330710791
particles: 1204
bonds: 6743
slit_bonds: 4700
coordination_number: 3.393687708
broken_bonds: {tensile: 266, shear: 11}
steps: 29466
dt: 1.900020155e-07  # s
dt_critical: 2.111133505e-07  # s
wall_seconds: 6.943572758
setup_seconds: 0.003947441
particle_steps_per_second: 5109338.555
neighbour_rebuilds: 32
stop_reason: post_peak
energy: {boundary_work: 7.085996816, initial: 3.18612533e-30, kinetic: 0.003768381045, bonds: 0.7017940618, contacts: 1.839786817, damping: 1.520526402, friction: 2.645596755, broken_bonds: 0.36490269, balance_error: -0.001357848484}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3847885768
  mean_overlap: 0.01101227702
  max_overlap: 0.0524507525
  residual_stress: 58958676.26  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:30:39Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
