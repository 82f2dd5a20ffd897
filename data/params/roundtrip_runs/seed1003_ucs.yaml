test: ucs
config: <calibration>
E: 1.949813232e+10  # Pa, gauge strain
nu: 0.2043511744
sigma_c: 35158156.12  # Pa
E_platen: 1.816471051e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 69032.87813  # N
peak_strain: 0.002418582848
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 3117, shear: 64}
steps: 17375
dt: 3.228790357e-07  # s
dt_critical: 3.587544841e-07  # s
wall_seconds: 14.70306336
setup_seconds: 0.029143726
particle_steps_per_second: 5705375.671
neighbour_rebuilds: 13
stop_reason: post_peak
energy: {boundary_work: 10.16875537, initial: 0, kinetic: 0.02220378091, bonds: 4.789737716, contacts: 0.4408216539, damping: 3.502051991, friction: 0.5156117767, broken_bonds: 0.9034971167, balance_error: 0.0005082893282}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.389613447
  mean_overlap: 0.001152372156
  max_overlap: 0.007282509054
  residual_stress: 15147518.57  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.880685174  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3278945413  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:08Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
