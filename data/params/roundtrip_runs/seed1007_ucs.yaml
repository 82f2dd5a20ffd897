test: ucs
config: <calibration>
E: 1.872756772e+10  # Pa, gauge strain
nu: 0.211658763
sigma_c: 33701398.51  # Pa
E_platen: 1.788717538e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 66172.54125  # N
peak_strain: 0.002024718404
particles: 4828
bonds: 16897
coordination_number: 6.99958575
broken_bonds: {tensile: 1117, shear: 689}
steps: 10739
dt: 3.27660084e-07  # s
dt_critical: 3.640667601e-07  # s
wall_seconds: 6.242288164
setup_seconds: 0.009875156
particle_steps_per_second: 8305911.332
neighbour_rebuilds: 15
stop_reason: post_peak
energy: {boundary_work: 8.160749848, initial: 0, kinetic: 0.01272093024, bonds: 3.25456927, contacts: 0.6993098853, damping: 2.180849973, friction: 1.34718385, broken_bonds: 0.6708959784, balance_error: 0.0005857352576}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3951547247
  mean_overlap: 0.0002961054734
  max_overlap: 0.001807906303
  residual_stress: 3535574.644  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.702894271  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4110152773  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:17:10Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
