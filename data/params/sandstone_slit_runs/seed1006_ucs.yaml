test: ucs
config: <calibration>
E: 1.845285004e+10  # Pa, gauge strain
nu: 0.2336967023
sigma_c: 132715646.2  # Pa
E_platen: 1.620517139e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 40}
peak_force: 260586.562  # N
peak_strain: 0.009279638328
particles: 4828
bonds: 28512
slit_bonds: 19928
coordination_number: 3.555923778
broken_bonds: {tensile: 2376, shear: 761}
steps: 49301
dt: 1.838001639e-07  # s
dt_critical: 2.042224043e-07  # s
wall_seconds: 68.27546364
setup_seconds: 1.939163583
particle_steps_per_second: 3486248.431
neighbour_rebuilds: 196
stop_reason: post_peak
energy: {boundary_work: 151.0259377, initial: 0, kinetic: 0.1653659586, bonds: 17.25936656, contacts: 62.07705086, damping: 16.48434543, friction: 47.82665082, broken_bonds: 7.06554495, balance_error: -0.0009774024985}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3896777258
  mean_overlap: 0.0009940607708
  max_overlap: 0.005086073735
  residual_stress: 4709856.843  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.930837667
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7975814321  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:32:23Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
