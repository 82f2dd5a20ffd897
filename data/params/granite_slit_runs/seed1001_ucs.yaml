test: ucs
config: <calibration>
E: 5.038223263e+10  # Pa, gauge strain
nu: 0.2482581332
sigma_c: 140669819.1  # Pa
E_platen: 4.317058507e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 14}
peak_force: 276204.5439  # N
peak_strain: 0.00402650383
particles: 4828
bonds: 28523
slit_bonds: 22860
coordination_number: 2.345898923
broken_bonds: {tensile: 2020, shear: 152}
steps: 58969
dt: 1.045851932e-07  # s
dt_critical: 1.162057702e-07  # s
wall_seconds: 88.259256
setup_seconds: 0.022389196
particle_steps_per_second: 3225750.419
neighbour_rebuilds: 138
stop_reason: post_peak
energy: {boundary_work: 71.48726151, initial: 0, kinetic: 0.09651450638, bonds: 6.025397618, contacts: 28.19462757, damping: 6.774402099, friction: 28.6113009, broken_bonds: 1.722371753, balance_error: -0.0008763387212}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3875792517
  mean_overlap: 0.002107733774
  max_overlap: 0.01260227749
  residual_stress: 28470379.92  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:11:05Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
