test: ucs
config: <calibration>
E: 1.835445502e+10  # Pa, gauge strain
nu: 0.2335696668
sigma_c: 123809559.8  # Pa
E_platen: 1.569273737e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 57}
peak_force: 243099.5023  # N
peak_strain: 0.008724441311
particles: 4828
bonds: 28351
slit_bonds: 19956
coordination_number: 3.477630489
broken_bonds: {tensile: 2271, shear: 521}
steps: 95938
dt: 1.842087474e-07  # s
dt_critical: 2.04676386e-07  # s
wall_seconds: 86.14685097
setup_seconds: 0.011153751
particle_steps_per_second: 5376733.552
neighbour_rebuilds: 219
stop_reason: post_peak
energy: {boundary_work: 128.529751, initial: 0, kinetic: 0.1021015651, bonds: 15.15641993, contacts: 50.21523918, damping: 14.59990517, friction: 42.72453355, broken_bonds: 5.646278015, balance_error: -0.00066345404}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 1564267.13  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:31:16Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
