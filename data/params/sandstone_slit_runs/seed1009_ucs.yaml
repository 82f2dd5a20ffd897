test: ucs
config: <calibration>
E: 1.854102526e+10  # Pa, gauge strain
nu: 0.2340384557
sigma_c: 128758161.4  # Pa
E_platen: 1.588149639e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 42}
peak_force: 252816.0588  # N
peak_strain: 0.008950113713
particles: 4828
bonds: 28405
slit_bonds: 19872
coordination_number: 3.534797017
broken_bonds: {tensile: 2201, shear: 611}
steps: 94051
dt: 1.826200111e-07  # s
dt_critical: 2.029111235e-07  # s
wall_seconds: 88.54510199
setup_seconds: 0.012838082
particle_steps_per_second: 5128213.959
neighbour_rebuilds: 555
stop_reason: post_peak
energy: {boundary_work: 137.2957175, initial: 0, kinetic: 0.06601445373, bonds: 15.95932469, contacts: 57.63797745, damping: 13.11770422, friction: 44.22874844, broken_bonds: 6.147085404, balance_error: -0.0008739278029}  # J; balance_error: (sum - work) / work
escaped_particles: 2  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1009
  porosity: 0.3928897497
  mean_overlap: 0.0006579488004
  max_overlap: 0.003792527337
  residual_stress: 3181621.195  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1009_ucs_curve.csv
  curve_png: seed1009_ucs_curve.png
  breaks_csv: seed1009_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:35:47Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
