test: brazilian
config: <calibration>
sigma_t: 11290069.11  # Pa, 2F/(pi D t)
first_breaks_radius: 0.300726097  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8048780488  # share within R/2; uniform = 0.25
peak_force: 22167.99886  # N
peak_strain: 0.005772155354
particles: 1204
bonds: 6673
slit_bonds: 4613
coordination_number: 3.42192691
broken_bonds: {tensile: 229, shear: 10}
steps: 26241
dt: 1.928241616e-07  # s
dt_critical: 2.142490685e-07  # s
wall_seconds: 9.314379268
setup_seconds: 0.71166506
particle_steps_per_second: 3391977.403
neighbour_rebuilds: 23
stop_reason: post_peak
energy: {boundary_work: 7.67593294, initial: 3.182120297e-30, kinetic: 0.009651890483, bonds: 0.8263292885, contacts: 2.28633301, damping: 1.387333564, friction: 2.865003314, broken_bonds: 0.2938457494, balance_error: -0.0009687581693}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1012
  porosity: 0.4019549054
  mean_overlap: 0.002983113007
  max_overlap: 0.01383097322
  residual_stress: 14332293.94  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.70753398
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1012_brazilian_curve.csv
  curve_png: seed1012_brazilian_curve.png
  breaks_csv: seed1012_brazilian_breaks.csv
  breaks_png: seed1012_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:25:37Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
