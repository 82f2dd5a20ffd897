test: ucs
config: <calibration>
E: 1.909305281e+10  # Pa, gauge strain
nu: 0.229157265
sigma_c: 129693977.7  # Pa
E_platen: 1.630070692e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 38}
peak_force: 254653.5298  # N
peak_strain: 0.009198683264
particles: 4828
bonds: 28644
slit_bonds: 20112
coordination_number: 3.534382767
broken_bonds: {tensile: 2198, shear: 558}
steps: 91456
dt: 1.864210107e-07  # s
dt_critical: 2.071344564e-07  # s
wall_seconds: 82.48777367
setup_seconds: 0.011423255
particle_steps_per_second: 5352909.266
neighbour_rebuilds: 298
stop_reason: post_peak
energy: {boundary_work: 137.2226566, initial: 5.099903098e-29, kinetic: 0.07148561544, bonds: 17.62243787, contacts: 56.0538566, damping: 13.77049103, friction: 43.82401575, broken_bonds: 5.75890828, balance_error: -0.0008851411742}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3856780634
  mean_overlap: 0.002724906962
  max_overlap: 0.01517647575
  residual_stress: 13961772.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:28:54Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
