test: ucs
config: <calibration>
E: 1.96158325e+10  # Pa, gauge strain
nu: 0.2070540341
sigma_c: 34323277.87  # Pa
E_platen: 1.835369018e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 67393.59852  # N
peak_strain: 0.002119119938
particles: 4828
bonds: 17160
coordination_number: 7.108533554
broken_bonds: {tensile: 1275, shear: 464}
steps: 18481
dt: 1.944225696e-07  # s
dt_critical: 2.160250773e-07  # s
wall_seconds: 9.62180259
setup_seconds: 0.006570599
particle_steps_per_second: 9273342.2
neighbour_rebuilds: 11
stop_reason: post_peak
energy: {boundary_work: 7.978572693, initial: 0, kinetic: 0.01875492434, bonds: 3.811519401, contacts: 0.5538993285, damping: 2.098996418, friction: 0.667881268, broken_bonds: 0.8291112381, balance_error: 0.0001992693866}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3896777258
  mean_overlap: 0.0009940607708
  max_overlap: 0.005086073735
  residual_stress: 12623511.68  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861410834  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:16:14Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
