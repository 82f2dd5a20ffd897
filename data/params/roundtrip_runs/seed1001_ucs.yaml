test: ucs
config: <calibration>
E: 2.017817188e+10  # Pa, gauge strain
nu: 0.2076674267
sigma_c: 35103693.79  # Pa
E_platen: 1.793884734e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 68925.94161  # N
peak_strain: 0.002262154964
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 1178, shear: 443}
steps: 17491
dt: 1.960353905e-07  # s
dt_critical: 2.178171006e-07  # s
wall_seconds: 8.34988394
setup_seconds: 0.00742556
particle_steps_per_second: 10113499.61
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 8.249611862, initial: 1.029445046e-27, kinetic: 0.02039425111, bonds: 3.862876666, contacts: 0.651655716, damping: 2.083871419, friction: 0.863967711, broken_bonds: 0.7678138571, balance_error: 0.0001173096117}  # J; balance_error: (sum - work) / work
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
  residual_stress: 28437861.32  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861833207  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:02Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
