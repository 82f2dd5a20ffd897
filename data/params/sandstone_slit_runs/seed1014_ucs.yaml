test: ucs
config: <calibration>
E: 1.845750077e+10  # Pa, gauge strain
nu: 0.2347275682
sigma_c: 128898620.4  # Pa
E_platen: 1.58690929e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 42}
peak_force: 253091.8493  # N
peak_strain: 0.00908662774
particles: 4828
bonds: 28406
slit_bonds: 19894
coordination_number: 3.526097763
broken_bonds: {tensile: 2527, shear: 678}
steps: 50225
dt: 1.832658986e-07  # s
dt_critical: 2.036287762e-07  # s
wall_seconds: 72.63338556
setup_seconds: 0.012269456
particle_steps_per_second: 3338496.452
neighbour_rebuilds: 115
stop_reason: post_peak
energy: {boundary_work: 146.7305068, initial: 2.580761517e-28, kinetic: 0.09824904121, bonds: 17.25837472, contacts: 60.43177922, damping: 15.5045435, friction: 46.41902421, broken_bonds: 6.880039516, balance_error: -0.0009438842697}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1014
  porosity: 0.3935729307
  mean_overlap: 0.0003611356978
  max_overlap: 0.001982961672
  residual_stress: 1623279.407  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1014_ucs_curve.csv
  curve_png: seed1014_ucs_curve.png
  breaks_csv: seed1014_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:38:17Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
