test: ucs
config: <calibration>
E: 1.865170405e+10  # Pa, gauge strain
nu: 0.2272543704
sigma_c: 77733798.89  # Pa
E_platen: 1.761771577e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 20}
peak_force: 152629.9572  # N
peak_strain: 0.005541598592
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 3390, shear: 0}
steps: 99265
dt: 2.202234019e-07  # s
dt_critical: 2.752792524e-07  # s
wall_seconds: 81.34395506
setup_seconds: 2.201940646
particle_steps_per_second: 5891666.069
neighbour_rebuilds: 45
stop_reason: post_peak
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
  residual_stress: 15867414.58  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.192632144
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.2009738345  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: e78b065
  date: 2026-12-14T02:53:31Z
  command: ""
