test: ucs
config: <calibration>
E: 1.958332253e+10  # Pa, gauge strain
nu: 0.2042838755
sigma_c: 35213646.18  # Pa
E_platen: 1.823346754e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 69141.83261  # N
peak_strain: 0.002198036597
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 1675, shear: 576}
steps: 19801
dt: 1.981207555e-07  # s
dt_critical: 2.201341727e-07  # s
wall_seconds: 9.739811047
setup_seconds: 0.006781669
particle_steps_per_second: 9815306.225
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 9.087399856, initial: 0, kinetic: 0.01109283342, bonds: 3.933387281, contacts: 0.6953279454, damping: 2.393649851, friction: 1.005553791, broken_bonds: 1.050539932, balance_error: 0.0002367870531}  # J; balance_error: (sum - work) / work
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
  residual_stress: 15179679.97  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861410834  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:15:57Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
