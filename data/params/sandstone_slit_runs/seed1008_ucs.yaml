test: ucs
config: <calibration>
E: 1.886732527e+10  # Pa, gauge strain
nu: 0.2230617431
sigma_c: 127572449  # Pa
E_platen: 1.609864407e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 32}
peak_force: 250487.9178  # N
peak_strain: 0.008929364003
particles: 4828
bonds: 28474
slit_bonds: 19900
coordination_number: 3.551781276
broken_bonds: {tensile: 2479, shear: 695}
steps: 47710
dt: 1.85194264e-07  # s
dt_critical: 2.057714044e-07  # s
wall_seconds: 66.33825918
setup_seconds: 0.013008144
particle_steps_per_second: 3472262.957
neighbour_rebuilds: 430
stop_reason: post_peak
energy: {boundary_work: 144.4264932, initial: 3.512703176e-28, kinetic: 0.1674222263, bonds: 16.61848705, contacts: 58.20106175, damping: 16.11806912, friction: 46.24579573, broken_bonds: 6.935703092, balance_error: -0.0009181697171}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.3895395575
  mean_overlap: 0.001314415842
  max_overlap: 0.007156735527
  residual_stress: 6536692.819  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:32:35Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
