test: ucs
config: <calibration>
E: 1.90202841e+10  # Pa, gauge strain
nu: 0.2035859868
sigma_c: 33521502.89  # Pa
E_platen: 1.796517842e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 65819.31704  # N
peak_strain: 0.002051744207
particles: 4828
bonds: 16924
coordination_number: 7.010770505
broken_bonds: {tensile: 1238, shear: 412}
steps: 18151
dt: 1.941272081e-07  # s
dt_critical: 2.156968979e-07  # s
wall_seconds: 8.683802984
setup_seconds: 0.006626094
particle_steps_per_second: 10091549.54
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 8.026215448, initial: 0, kinetic: 0.02247294325, bonds: 3.619998385, contacts: 0.5129880884, damping: 2.307695729, friction: 0.7945643003, broken_bonds: 0.7691957823, balance_error: 8.718699648e-05}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 4175291.251  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861833207  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:25Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
