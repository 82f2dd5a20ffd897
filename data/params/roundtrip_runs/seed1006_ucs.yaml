test: ucs
config: <calibration>
E: 1.960669531e+10  # Pa, gauge strain
nu: 0.2070511264
sigma_c: 34207387.64  # Pa
E_platen: 1.834594473e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 67166.04858  # N
peak_strain: 0.002144564621
particles: 4828
bonds: 17160
coordination_number: 7.108533554
broken_bonds: {tensile: 1297, shear: 469}
steps: 18481
dt: 1.944620664e-07  # s
dt_critical: 2.160689627e-07  # s
wall_seconds: 8.965723449
setup_seconds: 0.00691412
particle_steps_per_second: 9951931.766
neighbour_rebuilds: 11
stop_reason: post_peak
energy: {boundary_work: 7.966003907, initial: 0, kinetic: 0.02148348701, bonds: 3.593969133, contacts: 0.531161875, damping: 2.253861725, friction: 0.7337352926, broken_bonds: 0.8334236053, balance_error: 0.0002047716085}  # J; balance_error: (sum - work) / work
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
  residual_stress: 12618384.32  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861833207  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:31Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
