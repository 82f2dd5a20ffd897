test: ucs
config: <calibration>
E: 1.859313524e+10  # Pa, gauge strain
nu: 0.2366499958
sigma_c: 128876397.5  # Pa
E_platen: 1.58614447e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 32}
peak_force: 253048.2148  # N
peak_strain: 0.009101402688
particles: 4828
bonds: 28404
slit_bonds: 19906
coordination_number: 3.52029826
broken_bonds: {tensile: 2606, shear: 820}
steps: 47095
dt: 1.875332263e-07  # s
dt_critical: 2.083702515e-07  # s
wall_seconds: 64.03839271
setup_seconds: 1.455680309
particle_steps_per_second: 3550599.108
neighbour_rebuilds: 236
stop_reason: post_peak
energy: {boundary_work: 150.2834218, initial: 4.572821465e-28, kinetic: 0.1283409337, bonds: 16.43153821, contacts: 60.53323283, damping: 16.08441479, friction: 49.39869448, broken_bonds: 7.559209288, balance_error: -0.0009847480123}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3951547247
  mean_overlap: 0.0002961054734
  max_overlap: 0.001807906303
  residual_stress: 1322161.648  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.446673092
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7975814321  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:34:01Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
