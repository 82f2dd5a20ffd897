test: brazilian
config: <calibration>
sigma_t: 11362818.73  # Pa, 2F/(pi D t)
first_breaks_radius: 0.362865984  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8571428571  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5569620253  # share within R/2; uniform = 0.25
peak_force: 22310.84241  # N
peak_strain: 0.004707563302
particles: 1204
bonds: 6775
slit_bonds: 5423
coordination_number: 2.245847176
broken_bonds: {tensile: 171, shear: 2}
steps: 32781
dt: 1.113833963e-07  # s
dt_critical: 1.237593292e-07  # s
wall_seconds: 11.26116314
setup_seconds: 0.838403127
particle_steps_per_second: 3504817.711
neighbour_rebuilds: 9
stop_reason: post_peak
energy: {boundary_work: 3.963772877, initial: 1.362806231e-28, kinetic: 0.005244073129, bonds: 0.2275405539, contacts: 1.275071577, damping: 0.7504884029, friction: 1.611722156, broken_bonds: 0.08975196849, balance_error: -0.0009975712892}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1013
  porosity: 0.3857971624
  mean_overlap: 0.01025879479
  max_overlap: 0.05587399147
  residual_stress: 145816830.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.833372152
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1013_brazilian_curve.csv
  curve_png: seed1013_brazilian_curve.png
  breaks_csv: seed1013_brazilian_breaks.csv
  breaks_png: seed1013_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:28:05Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
