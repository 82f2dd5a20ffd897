test: ucs
config: <calibration>
E: 5.170967912e+10  # Pa, gauge strain
nu: 0.2530100572
sigma_c: 72063654.67  # Pa
E_platen: 4.562098117e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 12}
peak_force: 141496.6551  # N
peak_strain: 0.002306073728
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 4745, shear: 0}
steps: 25381
dt: 1.977503986e-07  # s
dt_critical: 2.197226652e-07  # s
wall_seconds: 19.95318555
setup_seconds: 0.018038318
particle_steps_per_second: 6141348.592
neighbour_rebuilds: 12
stop_reason: post_peak
energy: {boundary_work: 24.85820289, initial: 0, kinetic: 0.01616140475, bonds: 11.39638044, contacts: 0.6612250257, damping: 9.713608073, friction: 0.5132904301, broken_bonds: 2.56844524, balance_error: 0.00043879785}  # J; balance_error: (sum - work) / work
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
  residual_stress: 87275404.06  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.887895051  # neighbours per sphere within 0.1 x their mean radius, over the 1677 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4523954588  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:50:59Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
