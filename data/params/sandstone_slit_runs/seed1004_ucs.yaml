test: ucs
config: <calibration>
E: 1.910071724e+10  # Pa, gauge strain
nu: 0.2284195322
sigma_c: 130976126.1  # Pa
E_platen: 1.628964518e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 42}
peak_force: 257171.0221  # N
peak_strain: 0.009392643705
particles: 4828
bonds: 28644
slit_bonds: 20112
coordination_number: 3.534382767
broken_bonds: {tensile: 2371, shear: 649}
steps: 50275
dt: 1.861355186e-07  # s
dt_critical: 2.068172429e-07  # s
wall_seconds: 73.24958884
setup_seconds: 2.102615453
particle_steps_per_second: 3313707.337
neighbour_rebuilds: 224
stop_reason: post_peak
energy: {boundary_work: 147.9183708, initial: 5.091392475e-29, kinetic: 0.0996174415, bonds: 17.71908345, contacts: 59.88581856, damping: 16.48030222, friction: 47.08491032, broken_bonds: 6.500318628, balance_error: -0.001002716367}  # J; balance_error: (sum - work) / work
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
  residual_stress: 13938473.26  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.09072074
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:16:35Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
