test: ucs
config: <calibration>
E: 1.961244585e+10  # Pa, gauge strain
nu: 0.2101671879
sigma_c: 34202405.44  # Pa
E_platen: 1.794666508e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 67156.26606  # N
peak_strain: 0.002143199824
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 1218, shear: 398}
steps: 19825
dt: 1.908728363e-07  # s
dt_critical: 2.120809292e-07  # s
wall_seconds: 9.633559333
setup_seconds: 0.007477248
particle_steps_per_second: 9935590.439
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 8.065186392, initial: 1.668208402e-27, kinetic: 0.01969004603, bonds: 3.931153355, contacts: 0.5515799686, damping: 2.035485326, friction: 0.7873047071, broken_bonds: 0.7410758353, balance_error: 0.0001367415536}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 15522029.97  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861410834  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:15:46Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
