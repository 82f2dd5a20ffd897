test: ucs
config: <calibration>
E: 1.847549945e+10  # Pa, gauge strain
nu: 0.2381707207
sigma_c: 132738022.3  # Pa
E_platen: 1.621760625e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 58}
peak_force: 260630.4972  # N
peak_strain: 0.009133936341
particles: 4828
bonds: 28512
slit_bonds: 20076
coordination_number: 3.494614747
broken_bonds: {tensile: 2562, shear: 820}
steps: 54869
dt: 1.832178594e-07  # s
dt_critical: 2.035753993e-07  # s
wall_seconds: 80.08860518
setup_seconds: 0.012798615
particle_steps_per_second: 3307680.679
neighbour_rebuilds: 301
stop_reason: post_peak
energy: {boundary_work: 158.0670426, initial: 0, kinetic: 0.1575642727, bonds: 16.93792136, contacts: 64.19084969, damping: 17.58499365, friction: 51.26777014, broken_bonds: 7.762068871, balance_error: -0.001005472722}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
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
  residual_stress: 4725511.328  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:30:50Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
