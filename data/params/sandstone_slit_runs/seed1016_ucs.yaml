test: ucs
config: <calibration>
E: 1.87919758e+10  # Pa, gauge strain
nu: 0.2279873817
sigma_c: 125889183.5  # Pa
E_platen: 1.611407659e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 31}
peak_force: 247182.8338  # N
peak_strain: 0.009536473743
particles: 4828
bonds: 28582
slit_bonds: 20032
coordination_number: 3.541839271
broken_bonds: {tensile: 2774, shear: 725}
steps: 47881
dt: 1.860294513e-07  # s
dt_critical: 2.066993904e-07  # s
wall_seconds: 80.63698374
setup_seconds: 2.212830348
particle_steps_per_second: 2866792.101
neighbour_rebuilds: 230
stop_reason: post_peak
energy: {boundary_work: 149.8566067, initial: 7.159770668e-28, kinetic: 0.1978389928, bonds: 15.52155495, contacts: 56.17143196, damping: 18.05097538, friction: 52.27008456, broken_bonds: 7.496305407, balance_error: -0.0009903832079}  # J; balance_error: (sum - work) / work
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
  residual_stress: 16608963.39  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.199935251
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1016_ucs_curve.csv
  curve_png: seed1016_ucs_curve.png
  breaks_csv: seed1016_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:29:58Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
