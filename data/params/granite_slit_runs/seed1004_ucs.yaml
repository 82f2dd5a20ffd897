test: ucs
config: <calibration>
E: 5.1135492e+10  # Pa, gauge strain
nu: 0.2420506557
sigma_c: 159769257.9  # Pa
E_platen: 4.310243732e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 36}
peak_force: 313706.2043  # N
peak_strain: 0.004700757841
particles: 4828
bonds: 28644
slit_bonds: 22938
coordination_number: 2.363711682
broken_bonds: {tensile: 1895, shear: 223}
steps: 67796
dt: 1.075839502e-07  # s
dt_critical: 1.195377225e-07  # s
wall_seconds: 107.4893673
setup_seconds: 2.465909544
particle_steps_per_second: 3045129.915
neighbour_rebuilds: 75
stop_reason: post_peak
energy: {boundary_work: 79.34839336, initial: 1.362806231e-28, kinetic: 0.07078591225, bonds: 6.969907936, contacts: 33.01128097, damping: 7.596039321, friction: 29.67851276, broken_bonds: 1.959647098, balance_error: -0.0007841288308}  # J; balance_error: (sum - work) / work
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
  residual_stress: 37308925.41  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.452183602
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:14:31Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
