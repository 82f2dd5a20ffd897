test: ucs
config: <calibration>
E: 1.957508375e+10  # Pa, gauge strain
nu: 0.2042798101
sigma_c: 35053458.66  # Pa
E_platen: 1.82261564e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 68827.30514  # N
peak_strain: 0.002198723603
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 1556, shear: 531}
steps: 19141
dt: 1.981610036e-07  # s
dt_critical: 2.201788928e-07  # s
wall_seconds: 9.203026852
setup_seconds: 0.007185706
particle_steps_per_second: 10041560.18
neighbour_rebuilds: 6
stop_reason: post_peak
energy: {boundary_work: 8.774866102, initial: 0, kinetic: 0.02054741088, bonds: 3.486678644, contacts: 0.6034721791, damping: 2.572790535, friction: 1.119156775, broken_bonds: 0.9734644867, balance_error: 0.0001417605273}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.389613447
  mean_overlap: 0.001152372156
  max_overlap: 0.007282509054
  residual_stress: 15173514.37  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861833207  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:14Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
