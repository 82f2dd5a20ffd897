test: ucs
config: <calibration>
E: 1.925196677e+10  # Pa, gauge strain
nu: 0.2322140507
sigma_c: 80276231.67  # Pa
E_platen: 1.798075548e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 21}
peak_force: 157622.0123  # N
peak_strain: 0.005715176052
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 3486, shear: 0}
steps: 103171
dt: 2.20563022e-07  # s
dt_critical: 2.757037774e-07  # s
wall_seconds: 84.97877393
setup_seconds: 2.14270372
particle_steps_per_second: 5861576.544
neighbour_rebuilds: 36
stop_reason: post_peak
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3875792517
  mean_overlap: 0.002107733774
  max_overlap: 0.01260227749
  residual_stress: 29738353.59  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.130935646
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.2009738345  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: e78b065
  date: 2026-12-14T02:52:02Z
  command: ""
