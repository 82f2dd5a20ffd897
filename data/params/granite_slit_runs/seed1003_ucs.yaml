test: ucs
config: <calibration>
E: 5.043529795e+10  # Pa, gauge strain
nu: 0.2483715664
sigma_c: 156732959.5  # Pa
E_platen: 4.274453196e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 22}
peak_force: 307744.4464  # N
peak_strain: 0.004258670642
particles: 4828
bonds: 28506
slit_bonds: 22942
coordination_number: 2.304888152
broken_bonds: {tensile: 2054, shear: 226}
steps: 64579
dt: 1.07054912e-07  # s
dt_critical: 1.189499022e-07  # s
wall_seconds: 125.9670364
setup_seconds: 0.017423526
particle_steps_per_second: 2475150.809
neighbour_rebuilds: 153
stop_reason: post_peak
energy: {boundary_work: 84.03353465, initial: 0, kinetic: 0.07405804916, bonds: 6.38316732, contacts: 34.12911895, damping: 7.417140151, friction: 33.85014089, broken_bonds: 2.106775525, balance_error: -0.0008702926555}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.389613447
  mean_overlap: 0.001152372156
  max_overlap: 0.007282509054
  residual_stress: 15190865.23  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:14:08Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
