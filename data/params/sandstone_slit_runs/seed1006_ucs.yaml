test: ucs
config: <calibration>
E: 1.84771001e+10  # Pa, gauge strain
nu: 0.2372037934
sigma_c: 132043434.1  # Pa
E_platen: 1.621687504e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 57}
peak_force: 259266.6766  # N
peak_strain: 0.00952020517
particles: 4828
bonds: 28512
slit_bonds: 20076
coordination_number: 3.494614747
broken_bonds: {tensile: 2624, shear: 779}
steps: 54811
dt: 1.829852112e-07  # s
dt_critical: 2.033169013e-07  # s
wall_seconds: 80.01969575
setup_seconds: 1.993401424
particle_steps_per_second: 3307029.669
neighbour_rebuilds: 301
stop_reason: post_peak
energy: {boundary_work: 155.3085228, initial: 0, kinetic: 0.1254806043, bonds: 16.34283013, contacts: 62.02888897, damping: 17.45774776, friction: 51.56310024, broken_bonds: 7.629929493, balance_error: -0.0009903522016}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3896777258
  mean_overlap: 0.0009940607708
  max_overlap: 0.005086073735
  residual_stress: 4719571.251  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.981148429
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:18:45Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
