test: brazilian
config: <calibration>
sigma_t: 6958271.617  # Pa, 2F/(pi D t)
first_breaks_radius: 0.291070517  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8571428571  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5068493151  # share within R/2; uniform = 0.25
peak_force: 13662.53437  # N
peak_strain: 0.004815199334
particles: 1204
bonds: 6743
slit_bonds: 5438
coordination_number: 2.167774086
broken_bonds: {tensile: 119, shear: 4}
steps: 44353
dt: 1.090113994e-07  # s
dt_critical: 1.211237771e-07  # s
wall_seconds: 10.43372967
setup_seconds: 0.670973794
particle_steps_per_second: 5118113.436
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 2.999104805, initial: 8.517538943e-30, kinetic: 0.002440616664, bonds: 0.1069252683, contacts: 0.6204402152, damping: 0.5839050009, friction: 1.613740772, broken_bonds: 0.06853529732, balance_error: -0.001039521499}  # J; balance_error: (sum - work) / work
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
  residual_stress: 157615526.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.66593732
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:16:57Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
