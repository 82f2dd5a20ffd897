test: ucs
config: <calibration>
E: 2.000932004e+10  # Pa, gauge strain
nu: 0.2096952741
sigma_c: 34971089.77  # Pa
E_platen: 1.826049304e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 68665.57421  # N
peak_strain: 0.002123572852
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 1102, shear: 566}
steps: 57565
dt: 2.201978802e-07  # s
dt_critical: 2.752473503e-07  # s
wall_seconds: 59.728837
setup_seconds: 0.029439407
particle_steps_per_second: 4653092.777
neighbour_rebuilds: 5
stop_reason: post_peak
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
  residual_stress: 15665865.02  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.1064333913  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: ec41607
  date: 2026-12-14T03:51:12Z
  command: ""
