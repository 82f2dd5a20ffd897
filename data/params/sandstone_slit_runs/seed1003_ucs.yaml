test: ucs
config: <calibration>
E: 1.886143644e+10  # Pa, gauge strain
nu: 0.2282225503
sigma_c: 131237167.8  # Pa
E_platen: 1.610282552e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 63}
peak_force: 257683.5764  # N
peak_strain: 0.009233050889
particles: 4828
bonds: 28506
slit_bonds: 19976
coordination_number: 3.533554267
broken_bonds: {tensile: 2254, shear: 604}
steps: 99753
dt: 1.855042956e-07  # s
dt_critical: 2.06115884e-07  # s
wall_seconds: 91.64709485
setup_seconds: 0.011000599
particle_steps_per_second: 5255021.829
neighbour_rebuilds: 564
stop_reason: post_peak
energy: {boundary_work: 140.2316526, initial: 0, kinetic: 0.1191656284, bonds: 16.85662055, contacts: 60.03645661, damping: 14.21648373, friction: 42.74226552, broken_bonds: 6.133701293, balance_error: -0.0008960846534}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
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
  residual_stress: 5684736.309  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:29:00Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
