test: ucs
config: <calibration>
E: 5.040281043e+10  # Pa, gauge strain
nu: 0.2409142538
sigma_c: 151026446.7  # Pa
E_platen: 4.274175573e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 14}
peak_force: 296539.7347  # N
peak_strain: 0.004027873424
particles: 4828
bonds: 28474
slit_bonds: 22700
coordination_number: 2.391880696
broken_bonds: {tensile: 1867, shear: 187}
steps: 57251
dt: 1.069039989e-07  # s
dt_critical: 1.18782221e-07  # s
wall_seconds: 104.7819376
setup_seconds: 2.151179819
particle_steps_per_second: 2637933.925
neighbour_rebuilds: 146
stop_reason: post_peak
energy: {boundary_work: 75.66210378, initial: 9.390586685e-28, kinetic: 0.08074204106, bonds: 6.959457676, contacts: 31.63537284, damping: 6.428968521, friction: 28.6887306, broken_bonds: 1.805245596, balance_error: -0.0008404008991}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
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
  residual_stress: 17474684.73  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.137009202
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:20:20Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
