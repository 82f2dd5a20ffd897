test: ucs
config: <calibration>
E: 1.88636124e+10  # Pa, gauge strain
nu: 0.2221224534
sigma_c: 127136655.1  # Pa
E_platen: 1.609376663e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 32}
peak_force: 249632.2385  # N
peak_strain: 0.008890378194
particles: 4828
bonds: 28474
slit_bonds: 19900
coordination_number: 3.551781276
broken_bonds: {tensile: 2499, shear: 654}
steps: 47817
dt: 1.849591062e-07  # s
dt_critical: 2.05510118e-07  # s
wall_seconds: 72.70853972
setup_seconds: 1.988358416
particle_steps_per_second: 3175149.396
neighbour_rebuilds: 425
stop_reason: post_peak
energy: {boundary_work: 142.6223045, initial: 3.508287627e-28, kinetic: 0.1708964436, bonds: 16.97636802, contacts: 56.74790487, damping: 15.87706017, friction: 46.02979571, broken_bonds: 6.6780947, balance_error: -0.0009469204981}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.3895395575
  mean_overlap: 0.001314415842
  max_overlap: 0.007156735527
  residual_stress: 6528476.045  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.976251119
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:20:44Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
