test: ucs
config: <calibration>
E: 1.979317875e+10  # Pa, gauge strain
nu: 0.2040662508
sigma_c: 35146462.14  # Pa
E_platen: 1.83891632e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 69009.91707  # N
peak_strain: 0.002198517862
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 1187, shear: 609}
steps: 50324
dt: 2.285593447e-07  # s
dt_critical: 2.856991809e-07  # s
wall_seconds: 45.18677773
setup_seconds: 0.008603669
particle_steps_per_second: 5376888.644
neighbour_rebuilds: 9
stop_reason: post_peak
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.389613447
  mean_overlap: 0.001152372156
  max_overlap: 0.007282509054
  residual_stress: 15320342.63  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.1064333913  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: ec41607
  date: 2026-12-14T03:51:52Z
  command: ""
