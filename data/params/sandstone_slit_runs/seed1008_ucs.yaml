test: ucs
config: <calibration>
E: 1.885045526e+10  # Pa, gauge strain
nu: 0.2233428547
sigma_c: 127201271.5  # Pa
E_platen: 1.609177202e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 32}
peak_force: 249759.1126  # N
peak_strain: 0.008872500034
particles: 4828
bonds: 28474
slit_bonds: 19900
coordination_number: 3.551781276
broken_bonds: {tensile: 2259, shear: 583}
steps: 86191
dt: 1.85242794e-07  # s
dt_critical: 2.058253266e-07  # s
wall_seconds: 80.96221674
setup_seconds: 0.011860598
particle_steps_per_second: 5139806.749
neighbour_rebuilds: 622
stop_reason: post_peak
energy: {boundary_work: 132.1086458, initial: 3.514151979e-28, kinetic: 0.1367236535, bonds: 17.20056596, contacts: 54.38306471, damping: 13.79322232, friction: 40.41046282, broken_bonds: 6.044816943, balance_error: -0.000907547019}  # J; balance_error: (sum - work) / work
escaped_particles: 2  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.3895395575
  mean_overlap: 0.001314415842
  max_overlap: 0.007156735527
  residual_stress: 6539388.855  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:33:40Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
