test: ucs
config: <calibration>
E: 1.953831191e+10  # Pa, gauge strain
nu: 0.204295897
sigma_c: 35127056.27  # Pa
E_platen: 1.835292331e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 68971.81373  # N
peak_strain: 0.002221918193
particles: 4828
bonds: 17213
coordination_number: 7.130488815
broken_bonds: {tensile: 1528, shear: 488}
steps: 19801
dt: 1.93890558e-07  # s
dt_critical: 2.154339533e-07  # s
wall_seconds: 9.839887842
setup_seconds: 0.006506447
particle_steps_per_second: 9715479.438
neighbour_rebuilds: 8
stop_reason: post_peak
energy: {boundary_work: 8.769413586, initial: 9.383672261e-28, kinetic: 0.02001211591, bonds: 3.54811373, contacts: 0.5193101763, damping: 2.618807353, friction: 1.149118912, broken_bonds: 0.9148236546, balance_error: 8.80737415e-05}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.3895395575
  mean_overlap: 0.001314415842
  max_overlap: 0.007156735527
  residual_stress: 17461817.86  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861410834  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:16:26Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
