test: ucs
config: <calibration>
E: 1.919073402e+10  # Pa, gauge strain
nu: 0.232221493
sigma_c: 82946506.53  # Pa
E_platen: 1.795895596e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 20}
peak_force: 162865.0847  # N
peak_strain: 0.006109737367
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 3956, shear: 0}
steps: 19489
dt: 3.232684068e-07  # s
dt_critical: 3.591871187e-07  # s
wall_seconds: 9.806535613
setup_seconds: 0.009944716
particle_steps_per_second: 9594916.667
neighbour_rebuilds: 30
stop_reason: post_peak
energy: {boundary_work: 70.19948516, initial: 0, kinetic: 0.09521645033, bonds: 32.86756075, contacts: 2.213112329, damping: 27.24242926, friction: 1.131036132, broken_bonds: 6.691398561, balance_error: 0.0005878720591}  # J; balance_error: (sum - work) / work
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
  residual_stress: 29819983.26  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.887895051  # neighbours per sphere within 0.1 x their mean radius, over the 1677 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8307690931  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 2497382-dirty
  date: 2026-12-25T10:20:25Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
