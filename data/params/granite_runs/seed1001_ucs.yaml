test: ucs
config: <calibration>
E: 5.138616235e+10  # Pa, gauge strain
nu: 0.253342111
sigma_c: 72715564.62  # Pa
E_platen: 4.514656092e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 14}
peak_force: 142776.6773  # N
peak_strain: 0.002548641634
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 4569, shear: 0}
steps: 83665
dt: 1.132625752e-07  # s
dt_critical: 1.258473058e-07  # s
wall_seconds: 77.07019775
setup_seconds: 0.015264983
particle_steps_per_second: 5241126.036
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 22.63443011, initial: 0, kinetic: 0.01895170713, bonds: 10.32153772, contacts: 0.5561763284, damping: 9.011104413, friction: 0.354864377, broken_bonds: 2.376966453, balance_error: 0.0002284523174}  # J; balance_error: (sum - work) / work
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
  residual_stress: 86829151.79  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.2214944412  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 9ea45d6
  date: 2026-12-15T02:21:12Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
