test: ucs
config: <calibration>
E: 1.883463031e+10  # Pa, gauge strain
nu: 0.2314390038
sigma_c: 126564675.6  # Pa
E_platen: 1.595433199e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 52}
peak_force: 248509.1594  # N
peak_strain: 0.008800897979
particles: 4828
bonds: 28420
slit_bonds: 19819
coordination_number: 3.562966031
broken_bonds: {tensile: 2203, shear: 608}
steps: 47975
dt: 1.901616237e-07  # s
dt_critical: 2.112906931e-07  # s
wall_seconds: 67.59235061
setup_seconds: 0.011195321
particle_steps_per_second: 3426767.939
neighbour_rebuilds: 175
stop_reason: post_peak
energy: {boundary_work: 135.6510673, initial: 1.147005119e-28, kinetic: 0.08491722815, bonds: 16.45285025, contacts: 55.6131643, damping: 15.73178553, friction: 41.61899164, broken_bonds: 6.010724428, balance_error: -0.001021989291}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1011
  porosity: 0.3920293427
  mean_overlap: 0.0006483026244
  max_overlap: 0.00373171643
  residual_stress: 3129629.432  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1011_ucs_curve.csv
  curve_png: seed1011_ucs_curve.png
  breaks_csv: seed1011_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:36:04Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
