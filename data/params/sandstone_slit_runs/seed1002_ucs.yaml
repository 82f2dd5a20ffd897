test: ucs
config: <calibration>
E: 1.85627247e+10  # Pa, gauge strain
nu: 0.2356194159
sigma_c: 130290507.3  # Pa
E_platen: 1.592982483e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 43}
peak_force: 255824.8129  # N
peak_strain: 0.009369047412
particles: 4828
bonds: 28520
slit_bonds: 20035
coordination_number: 3.514913007
broken_bonds: {tensile: 2445, shear: 780}
steps: 49687
dt: 1.851746929e-07  # s
dt_critical: 2.057496587e-07  # s
wall_seconds: 64.32231862
setup_seconds: 1.85495677
particle_steps_per_second: 3729480.546
neighbour_rebuilds: 201
stop_reason: post_peak
energy: {boundary_work: 149.0311182, initial: 0, kinetic: 0.112881484, bonds: 16.12023926, contacts: 60.511291, damping: 16.45879687, friction: 48.41935556, broken_bonds: 7.260665044, balance_error: -0.0009923364865}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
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
  residual_stress: 5791299.676  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.846647009
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7975814321  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:28:37Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
