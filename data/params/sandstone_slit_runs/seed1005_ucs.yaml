test: ucs
config: <calibration>
E: 1.834529169e+10  # Pa, gauge strain
nu: 0.2326904622
sigma_c: 123777161.5  # Pa
E_platen: 1.568175143e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 56}
peak_force: 243035.8883  # N
peak_strain: 0.008643398019
particles: 4828
bonds: 28351
slit_bonds: 19956
coordination_number: 3.477630489
broken_bonds: {tensile: 2354, shear: 510}
steps: 50690
dt: 1.871606246e-07  # s
dt_critical: 2.079562495e-07  # s
wall_seconds: 81.51095698
setup_seconds: 1.905024454
particle_steps_per_second: 3002434.63
neighbour_rebuilds: 129
stop_reason: post_peak
energy: {boundary_work: 133.9739753, initial: 0, kinetic: 0.1776885605, bonds: 16.08221124, contacts: 53.76758198, damping: 15.59110838, friction: 42.58544141, broken_bonds: 5.647499102, balance_error: -0.0009139434798}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 1561656.711  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.893336185
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:18:44Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
