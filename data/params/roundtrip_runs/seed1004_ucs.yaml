test: ucs
config: <calibration>
E: 2.02525714e+10  # Pa, gauge strain
nu: 0.2058148084
sigma_c: 36362830.39  # Pa
E_platen: 1.740522474e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 20}
peak_force: 71398.25053  # N
peak_strain: 0.002505155558
particles: 4828
bonds: 17377
coordination_number: 7.198425849
broken_bonds: {tensile: 1595, shear: 565}
steps: 25521
dt: 2.000832585e-07  # s
dt_critical: 2.223147317e-07  # s
wall_seconds: 12.834171
setup_seconds: 0.007057892
particle_steps_per_second: 9600572.407
neighbour_rebuilds: 19
stop_reason: post_peak
energy: {boundary_work: 9.404722713, initial: 0, kinetic: 0.01960576044, bonds: 3.983455354, contacts: 0.790510107, damping: 2.581566507, friction: 1.016594392, broken_bonds: 1.014366115, balance_error: 0.0001462587781}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3856780634
  mean_overlap: 0.002724906962
  max_overlap: 0.01517647575
  residual_stress: 37266311.51  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861833207  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:19Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
