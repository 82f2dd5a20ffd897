test: ucs
config: <calibration>
E: 1.886595662e+10  # Pa, gauge strain
nu: 0.2332953324
sigma_c: 76961849.9  # Pa
E_platen: 1.742601425e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 25}
peak_force: 151114.2389  # N
peak_strain: 0.005722031388
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 3636, shear: 0}
steps: 107825
dt: 2.121668941e-07  # s
dt_critical: 2.652086176e-07  # s
wall_seconds: 82.79492737
setup_seconds: 2.294613266
particle_steps_per_second: 6287572.398
neighbour_rebuilds: 37
stop_reason: post_peak
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 16225275.18  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.284573833
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.2009738345  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: e78b065
  date: 2026-12-14T02:51:56Z
  command: ""
