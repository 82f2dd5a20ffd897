test: ucs
config: <calibration>
E: 1.848959023e+10  # Pa, gauge strain
nu: 0.2379992378
sigma_c: 132881813.6  # Pa
E_platen: 1.622614793e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 60}
peak_force: 260912.8308  # N
peak_strain: 0.009454418422
particles: 4828
bonds: 28512
slit_bonds: 20076
coordination_number: 3.494614747
broken_bonds: {tensile: 2444, shear: 756}
steps: 102642
dt: 1.832658714e-07  # s
dt_critical: 2.03628746e-07  # s
wall_seconds: 93.38661143
setup_seconds: 0.011680626
particle_steps_per_second: 5306494.886
neighbour_rebuilds: 401
stop_reason: post_peak
energy: {boundary_work: 147.5272228, initial: 0, kinetic: 0.1017748199, bonds: 16.35967706, contacts: 60.68479772, damping: 15.17172147, friction: 47.77874565, broken_bonds: 7.278696448, balance_error: -0.0009622379488}  # J; balance_error: (sum - work) / work
escaped_particles: 2  # fragments frozen after leaving the domain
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
  residual_stress: 4727460.348  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:31:25Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
