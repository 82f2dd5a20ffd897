test: ucs
config: <calibration>
E: 1.879693996e+10  # Pa, gauge strain
nu: 0.2331759773
sigma_c: 129135014.3  # Pa
E_platen: 1.620605525e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 38}
peak_force: 253556.0076  # N
peak_strain: 0.009286469937
particles: 4828
bonds: 28523
slit_bonds: 20046
coordination_number: 3.511599006
broken_bonds: {tensile: 2433, shear: 698}
steps: 49939
dt: 1.811773e-07  # s
dt_critical: 2.013081111e-07  # s
wall_seconds: 70.68119065
setup_seconds: 0.017058781
particle_steps_per_second: 3411169.079
neighbour_rebuilds: 192
stop_reason: post_peak
energy: {boundary_work: 144.800182, initial: 0, kinetic: 0.09800159889, bonds: 16.60617651, contacts: 58.9102933, damping: 16.44928651, friction: 45.73076566, broken_bonds: 6.872553247, balance_error: -0.000919233189}  # J; balance_error: (sum - work) / work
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
  residual_stress: 10649813.19  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:26:40Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
