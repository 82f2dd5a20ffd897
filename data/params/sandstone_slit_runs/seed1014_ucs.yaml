test: ucs
config: <calibration>
E: 1.845368687e+10  # Pa, gauge strain
nu: 0.2346841726
sigma_c: 127158958  # Pa
E_platen: 1.586897677e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 41}
peak_force: 249676.0302  # N
peak_strain: 0.008783186979
particles: 4828
bonds: 28406
slit_bonds: 19894
coordination_number: 3.526097763
broken_bonds: {tensile: 2372, shear: 585}
steps: 93435
dt: 1.833139232e-07  # s
dt_critical: 2.036821369e-07  # s
wall_seconds: 82.95654326
setup_seconds: 0.01207088
particle_steps_per_second: 5437837.237
neighbour_rebuilds: 136
stop_reason: post_peak
energy: {boundary_work: 136.3831409, initial: 2.581825943e-28, kinetic: 0.05752459816, bonds: 16.90504364, contacts: 56.08894042, damping: 13.33531702, friction: 43.66657983, broken_bonds: 6.206939461, balance_error: -0.0009003750707}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1014
  porosity: 0.3935729307
  mean_overlap: 0.0003611356978
  max_overlap: 0.001982961672
  residual_stress: 1623948.923  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1014_ucs_curve.csv
  curve_png: seed1014_ucs_curve.png
  breaks_csv: seed1014_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:40:48Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
