test: ucs
config: <calibration>
E: 4.960411558e+10  # Pa, gauge strain
nu: 0.2539406201
sigma_c: 159781290.6  # Pa
E_platen: 4.306923191e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 22}
peak_force: 313729.8304  # N
peak_strain: 0.004427879246
particles: 4828
bonds: 28512
slit_bonds: 22859
coordination_number: 2.341756421
broken_bonds: {tensile: 2011, shear: 252}
steps: 65284
dt: 1.057631128e-07  # s
dt_critical: 1.175145698e-07  # s
wall_seconds: 117.4974569
setup_seconds: 2.719930114
particle_steps_per_second: 2682535.949
neighbour_rebuilds: 99
stop_reason: post_peak
energy: {boundary_work: 86.43850654, initial: 0, kinetic: 0.06815819147, bonds: 7.166318141, contacts: 36.26599277, damping: 7.242067774, friction: 33.39745816, broken_bonds: 2.226451028, balance_error: -0.0008336617347}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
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
  residual_stress: 12632813.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.701525849
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:17:34Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
