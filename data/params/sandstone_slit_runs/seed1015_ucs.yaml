test: ucs
config: <calibration>
E: 1.846289674e+10  # Pa, gauge strain
nu: 0.2285818921
sigma_c: 128082353  # Pa
E_platen: 1.574126934e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 52}
peak_force: 251489.112  # N
peak_strain: 0.008775478922
particles: 4828
bonds: 28271
slit_bonds: 19602
coordination_number: 3.591135046
broken_bonds: {tensile: 2063, shear: 542}
steps: 89761
dt: 1.892581499e-07  # s
dt_critical: 2.102868333e-07  # s
wall_seconds: 81.85778002
setup_seconds: 0.010950133
particle_steps_per_second: 5294134.631
neighbour_rebuilds: 388
stop_reason: post_peak
energy: {boundary_work: 129.0835936, initial: 0, kinetic: 0.09908277841, bonds: 18.61709093, contacts: 54.37370381, damping: 13.08494785, friction: 37.31318892, broken_bonds: 5.479833718, balance_error: -0.0008966714108}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1015
  porosity: 0.3951886926
  mean_overlap: 0.0002875010214
  max_overlap: 0.001511435717
  residual_stress: 1217752.844  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1015_ucs_curve.csv
  curve_png: seed1015_ucs_curve.png
  breaks_csv: seed1015_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:42:22Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
