test: ucs
config: <calibration>
E: 1.841799639e+10  # Pa, gauge strain
nu: 0.2378337479
sigma_c: 128602320.6  # Pa
E_platen: 1.582840661e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 64}
peak_force: 252510.066  # N
peak_strain: 0.008839494417
particles: 4828
bonds: 28368
slit_bonds: 19786
coordination_number: 3.555095278
broken_bonds: {tensile: 2524, shear: 666}
steps: 101362
dt: 1.845290866e-07  # s
dt_critical: 2.050323184e-07  # s
wall_seconds: 91.33269264
setup_seconds: 0.011530188
particle_steps_per_second: 5358166.083
neighbour_rebuilds: 338
stop_reason: post_peak
energy: {boundary_work: 139.7010261, initial: 1.792934683e-28, kinetic: 0.1021178814, bonds: 17.44969882, contacts: 57.76289434, damping: 13.41941543, friction: 44.02309936, broken_bonds: 6.814170174, balance_error: -0.000927910832}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1012
  porosity: 0.3936115088
  mean_overlap: 0.0003498716113
  max_overlap: 0.001883278329
  residual_stress: 1663747.232  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1012_ucs_curve.csv
  curve_png: seed1012_ucs_curve.png
  breaks_csv: seed1012_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:38:27Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
