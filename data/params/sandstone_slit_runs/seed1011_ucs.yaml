test: ucs
config: <calibration>
E: 1.883226908e+10  # Pa, gauge strain
nu: 0.2305377612
sigma_c: 126881250.3  # Pa
E_platen: 1.594996222e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 55}
peak_force: 249130.7524  # N
peak_strain: 0.008717226966
particles: 4828
bonds: 28420
slit_bonds: 19819
coordination_number: 3.562966031
broken_bonds: {tensile: 2352, shear: 640}
steps: 50065
dt: 1.899201584e-07  # s
dt_critical: 2.110223982e-07  # s
wall_seconds: 78.04731827
setup_seconds: 1.925279244
particle_steps_per_second: 3097016.34
neighbour_rebuilds: 174
stop_reason: post_peak
energy: {boundary_work: 140.3387724, initial: 1.145563307e-28, kinetic: 0.08127726031, bonds: 17.00650115, contacts: 56.68847019, damping: 16.61154971, friction: 43.4677248, broken_bonds: 6.339909402, balance_error: -0.001021385147}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1011
  porosity: 0.3920293427
  mean_overlap: 0.0006483026244
  max_overlap: 0.00373171643
  residual_stress: 3125695.415  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.913040167
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1011_ucs_curve.csv
  curve_png: seed1011_ucs_curve.png
  breaks_csv: seed1011_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:25:01Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
