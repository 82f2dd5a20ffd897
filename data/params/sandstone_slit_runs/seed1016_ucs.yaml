test: ucs
config: <calibration>
E: 1.879442878e+10  # Pa, gauge strain
nu: 0.2291110116
sigma_c: 125630850.4  # Pa
E_platen: 1.611913427e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 31}
peak_force: 246675.5979  # N
peak_strain: 0.009420795384
particles: 4828
bonds: 28582
slit_bonds: 20032
coordination_number: 3.541839271
broken_bonds: {tensile: 2273, shear: 614}
steps: 85345
dt: 1.863147808e-07  # s
dt_critical: 2.070164231e-07  # s
wall_seconds: 76.73042986
setup_seconds: 0.011957142
particle_steps_per_second: 5370042.378
neighbour_rebuilds: 240
stop_reason: post_peak
energy: {boundary_work: 135.2372905, initial: 7.171738732e-28, kinetic: 0.1361229598, bonds: 16.06403199, contacts: 54.31994086, damping: 14.35622884, friction: 44.07580092, broken_bonds: 6.265448549, balance_error: -0.0001457912417}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1016
  porosity: 0.3850486512
  mean_overlap: 0.003178879083
  max_overlap: 0.01757046528
  residual_stress: 16636726.45  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1016_ucs_curve.csv
  curve_png: seed1016_ucs_curve.png
  breaks_csv: seed1016_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:43:00Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
