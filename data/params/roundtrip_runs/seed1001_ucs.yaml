test: ucs
config: <calibration>
E: 2.043884148e+10  # Pa, gauge strain
nu: 0.2075554126
sigma_c: 35381873.07  # Pa
E_platen: 1.822428069e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 69472.14533  # N
peak_strain: 0.002198230339
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 1127, shear: 635}
steps: 45673
dt: 2.289118201e-07  # s
dt_critical: 2.861397751e-07  # s
wall_seconds: 45.06473021
setup_seconds: 0.02775
particle_steps_per_second: 4893166.851
neighbour_rebuilds: 6
stop_reason: post_peak
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3875792517
  mean_overlap: 0.002107733774
  max_overlap: 0.01260227749
  residual_stress: 28713043.58  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.1064333913  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: ec41607
  date: 2026-12-14T03:50:54Z
  command: ""
