test: ucs
config: <calibration>
E: 1.834642885e+10  # Pa, gauge strain
nu: 0.2335876112
sigma_c: 123885153.7  # Pa
E_platen: 1.568618362e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 55}
peak_force: 243247.9305  # N
peak_strain: 0.009006449914
particles: 4828
bonds: 28351
slit_bonds: 19956
coordination_number: 3.477630489
broken_bonds: {tensile: 2458, shear: 595}
steps: 51429
dt: 1.841604883e-07  # s
dt_critical: 2.046227648e-07  # s
wall_seconds: 72.2686432
setup_seconds: 0.013188868
particle_steps_per_second: 3435780.734
neighbour_rebuilds: 149
stop_reason: post_peak
energy: {boundary_work: 138.4725196, initial: 0, kinetic: 0.1023743163, bonds: 15.83190958, contacts: 55.04740309, damping: 15.83926337, friction: 45.22784942, broken_bonds: 6.279974184, balance_error: -0.001038080631}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 1563622.22  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:30:32Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
