test: ucs
config: <calibration>
E: 1.884602722e+10  # Pa, gauge strain
nu: 0.2274503055
sigma_c: 131642257.2  # Pa
E_platen: 1.6085688e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 62}
peak_force: 258478.9676  # N
peak_strain: 0.009401223837
particles: 4828
bonds: 28506
slit_bonds: 19976
coordination_number: 3.533554267
broken_bonds: {tensile: 2469, shear: 664}
steps: 53837
dt: 1.852202073e-07  # s
dt_critical: 2.058002303e-07  # s
wall_seconds: 81.52462161
setup_seconds: 0.01220895
particle_steps_per_second: 3188301.042
neighbour_rebuilds: 360
stop_reason: post_peak
energy: {boundary_work: 150.3793705, initial: 0, kinetic: 0.2079085678, bonds: 16.48020243, contacts: 61.73878514, damping: 17.83008887, friction: 47.25906136, broken_bonds: 6.713544881, balance_error: -0.0009960090219}  # J; balance_error: (sum - work) / work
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
  residual_stress: 5675249.727  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:16:35Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
