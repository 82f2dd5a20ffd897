test: ucs
config: <calibration>
E: 1.874570645e+10  # Pa, gauge strain
nu: 0.2282227452
sigma_c: 126491565.2  # Pa
E_platen: 1.592757516e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 33}
peak_force: 248365.6076  # N
peak_strain: 0.008982658031
particles: 4828
bonds: 28404
slit_bonds: 19936
coordination_number: 3.507870754
broken_bonds: {tensile: 2252, shear: 651}
steps: 47490
dt: 1.878032356e-07  # s
dt_critical: 2.086702618e-07  # s
wall_seconds: 66.27800613
setup_seconds: 0.01230809
particle_steps_per_second: 3459393.748
neighbour_rebuilds: 169
stop_reason: post_peak
energy: {boundary_work: 143.4077823, initial: 4.588020475e-28, kinetic: 0.05718948884, bonds: 16.56920122, contacts: 58.87616162, damping: 15.0521039, friction: 46.43372934, broken_bonds: 6.290703115, balance_error: -0.0008973964919}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3951547247
  mean_overlap: 0.0002961054734
  max_overlap: 0.001807906303
  residual_stress: 1326556.211  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:32:21Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
