test: ucs
config: <calibration>
E: 4.985209259e+10  # Pa, gauge strain
nu: 0.2466119784
sigma_c: 66892627.59  # Pa
E_platen: 4.546321846e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 6}
peak_force: 131343.3671  # N
peak_strain: 0.00204825044
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 3834, shear: 0}
steps: 65011
dt: 1.144906821e-07  # s
dt_critical: 1.27211869e-07  # s
wall_seconds: 56.79421939
setup_seconds: 0.011575522
particle_steps_per_second: 5526497.439
neighbour_rebuilds: 13
stop_reason: post_peak
energy: {boundary_work: 18.01287031, initial: 0, kinetic: 0.01583951433, bonds: 7.861721135, contacts: 0.4342744316, damping: 7.50250482, friction: 0.3333277297, broken_bonds: 1.869738225, balance_error: 0.0002517948984}  # J; balance_error: (sum - work) / work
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
  residual_stress: 46329200.6  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.2214944412  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 9ea45d6
  date: 2026-12-15T02:22:20Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
