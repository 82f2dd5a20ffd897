test: ucs
config: <calibration>
E: 1.87652617e+10  # Pa, gauge strain
nu: 0.2289879182
sigma_c: 132991468  # Pa
E_platen: 1.615151655e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 48}
peak_force: 261128.1367  # N
peak_strain: 0.009284268206
particles: 4828
bonds: 28523
slit_bonds: 19899
coordination_number: 3.572493786
broken_bonds: {tensile: 2703, shear: 815}
steps: 52289
dt: 1.817531192e-07  # s
dt_critical: 2.019479102e-07  # s
wall_seconds: 67.19703546
setup_seconds: 0.007721068
particle_steps_per_second: 3756881.39
neighbour_rebuilds: 202
stop_reason: post_peak
energy: {boundary_work: 153.8178497, initial: 0, kinetic: 0.1102821176, bonds: 17.53470048, contacts: 61.3040232, damping: 16.9027591, friction: 50.01119731, broken_bonds: 7.802445484, balance_error: -0.0009910554173}  # J; balance_error: (sum - work) / work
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
  residual_stress: 10614532.92  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7975814321  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:28:38Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
