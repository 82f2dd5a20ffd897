test: ucs
config: <calibration>
E: 1.952966479e+10  # Pa, gauge strain
nu: 0.2042872744
sigma_c: 35138992.56  # Pa
E_platen: 1.834546958e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 68995.25058  # N
peak_strain: 0.002197898135
particles: 4828
bonds: 17213
coordination_number: 7.130488815
broken_bonds: {tensile: 1630, shear: 481}
steps: 20131
dt: 1.939299467e-07  # s
dt_critical: 2.154777186e-07  # s
wall_seconds: 9.806575064
setup_seconds: 0.006760509
particle_steps_per_second: 9910949.273
neighbour_rebuilds: 8
stop_reason: post_peak
energy: {boundary_work: 8.956846683, initial: 9.379860849e-28, kinetic: 0.02363059829, bonds: 3.813968302, contacts: 0.5535035079, damping: 2.62544207, friction: 1.006803236, broken_bonds: 0.9349563679, balance_error: 0.0001627133915}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.3895395575
  mean_overlap: 0.001314415842
  max_overlap: 0.007156735527
  residual_stress: 17454725.31  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861833207  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:43Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
