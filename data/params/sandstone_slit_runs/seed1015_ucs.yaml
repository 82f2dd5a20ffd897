test: ucs
config: <calibration>
E: 1.84534617e+10  # Pa, gauge strain
nu: 0.2278449281
sigma_c: 127796254.5  # Pa
E_platen: 1.573131e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 53}
peak_force: 250927.3589  # N
peak_strain: 0.009024885883
particles: 4828
bonds: 28271
slit_bonds: 19602
coordination_number: 3.591135046
broken_bonds: {tensile: 2223, shear: 612}
steps: 49687
dt: 1.889683129e-07  # s
dt_critical: 2.099647921e-07  # s
wall_seconds: 74.25630624
setup_seconds: 1.32079048
particle_steps_per_second: 3230551.695
neighbour_rebuilds: 222
stop_reason: post_peak
energy: {boundary_work: 140.6915789, initial: 0, kinetic: 0.09052384394, bonds: 18.22330691, contacts: 56.68958366, damping: 15.56581205, friction: 43.93029601, broken_bonds: 6.048003298, balance_error: -0.001023893304}  # J; balance_error: (sum - work) / work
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
  residual_stress: 1215720.681  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.308262201
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1015_ucs_curve.csv
  curve_png: seed1015_ucs_curve.png
  breaks_csv: seed1015_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:29:02Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
