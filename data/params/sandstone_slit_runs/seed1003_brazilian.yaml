test: brazilian
config: <calibration>
sigma_t: 14681418.25  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2989416584  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8571428571  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.462962963  # share within R/2; uniform = 0.25
peak_force: 28826.89732  # N
peak_strain: 0.01145757284
particles: 1204
bonds: 6738
slit_bonds: 4657
coordination_number: 3.456810631
broken_bonds: {tensile: 368, shear: 31}
steps: 36709
dt: 1.861275922e-07  # s
dt_critical: 2.068084358e-07  # s
wall_seconds: 8.966950511
setup_seconds: 0.690890127
particle_steps_per_second: 4928948.358
neighbour_rebuilds: 135
stop_reason: post_peak
energy: {boundary_work: 13.06968705, initial: 1.0320604e-29, kinetic: 0.008503986799, bonds: 0.8531160061, contacts: 4.244584427, damping: 2.481142572, friction: 4.901016224, broken_bonds: 0.562535497, balance_error: -0.0007868845592}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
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
  residual_stress: 33319797.34  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.688127631
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.595162864  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:30:38Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
