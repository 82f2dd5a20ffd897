test: ucs
config: <calibration>
E: 1.864174771e+10  # Pa, gauge strain
nu: 0.2269573053
sigma_c: 76940523.51  # Pa
E_platen: 1.760641429e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 18}
peak_force: 151072.3646  # N
peak_strain: 0.005648047942
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 3556, shear: 0}
steps: 57729
dt: 1.900619682e-07  # s
dt_critical: 2.111799647e-07  # s
wall_seconds: 30.28849493
setup_seconds: 0.014169634
particle_steps_per_second: 9202029.11
neighbour_rebuilds: 33
stop_reason: post_peak
energy: {boundary_work: 55.35595392, initial: 0, kinetic: 0.09551751756, bonds: 26.07528427, contacts: 1.716905689, damping: 21.25809444, friction: 0.9251956957, broken_bonds: 5.300729185, balance_error: 0.0002849356854}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.389613447
  mean_overlap: 0.001152372156
  max_overlap: 0.007282509054
  residual_stress: 15859839.28  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4008859809  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: b8e176d
  date: 2026-12-15T02:35:35Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
