test: ucs
config: <calibration>
E: 1.872958706e+10  # Pa, gauge strain
nu: 0.2333480972
sigma_c: 130777731  # Pa
E_platen: 1.606857983e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 33}
peak_force: 256781.4743  # N
peak_strain: 0.009187310891
particles: 4828
bonds: 28520
slit_bonds: 20144
coordination_number: 3.469759735
broken_bonds: {tensile: 2341, shear: 694}
steps: 48787
dt: 1.843536456e-07  # s
dt_critical: 2.04837384e-07  # s
wall_seconds: 74.38149187
setup_seconds: 0.017370255
particle_steps_per_second: 3166696.85
neighbour_rebuilds: 392
stop_reason: post_peak
energy: {boundary_work: 147.4152119, initial: 0, kinetic: 0.1280528781, bonds: 16.08179169, contacts: 61.43774104, damping: 15.72742466, friction: 47.17892352, broken_bonds: 6.719730811, balance_error: -0.0009385166629}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 5803244.634  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:14:25Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
