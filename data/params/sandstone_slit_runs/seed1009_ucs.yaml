test: ucs
config: <calibration>
E: 1.855436313e+10  # Pa, gauge strain
nu: 0.2330640268
sigma_c: 129639894.3  # Pa
E_platen: 1.588226707e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 42}
peak_force: 254547.3372  # N
peak_strain: 0.009291876263
particles: 4828
bonds: 28405
slit_bonds: 19872
coordination_number: 3.534797017
broken_bonds: {tensile: 2571, shear: 705}
steps: 51101
dt: 1.8234034e-07  # s
dt_critical: 2.026003777e-07  # s
wall_seconds: 82.28109789
setup_seconds: 2.036793836
particle_steps_per_second: 2998448.42
neighbour_rebuilds: 364
stop_reason: post_peak
energy: {boundary_work: 148.0701819, initial: 0, kinetic: 0.1123690071, bonds: 16.70324691, contacts: 58.82216439, damping: 15.91032215, friction: 49.30255261, broken_bonds: 7.071059055, balance_error: -0.0009613192089}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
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
  residual_stress: 3176311.765  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.023846269
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1009_ucs_curve.csv
  curve_png: seed1009_ucs_curve.png
  breaks_csv: seed1009_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:22:52Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
