test: ucs
config: <calibration>
E: 1.887622361e+10  # Pa, gauge strain
nu: 0.2301171619
sigma_c: 127718378.2  # Pa
E_platen: 1.616674591e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 32}
peak_force: 250774.4492  # N
peak_strain: 0.008791296327
particles: 4828
bonds: 28590
slit_bonds: 20048
coordination_number: 3.538525269
broken_bonds: {tensile: 1995, shear: 570}
steps: 46476
dt: 1.871092603e-07  # s
dt_critical: 2.078991781e-07  # s
wall_seconds: 66.18011265
setup_seconds: 0.012978097
particle_steps_per_second: 3390537.112
neighbour_rebuilds: 124
stop_reason: post_peak
energy: {boundary_work: 139.5021988, initial: 0, kinetic: 0.1065577865, bonds: 16.72576882, contacts: 57.92371877, damping: 15.98512609, friction: 43.0625354, broken_bonds: 5.565513298, balance_error: -0.0009532370347}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1013
  porosity: 0.3876508021
  mean_overlap: 0.002380484086
  max_overlap: 0.01529668285
  residual_stress: 12194533.32  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1013_ucs_curve.csv
  curve_png: seed1013_ucs_curve.png
  breaks_csv: seed1013_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:37:51Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
