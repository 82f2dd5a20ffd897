test: ucs
config: <calibration>
E: 4.992568348e+10  # Pa, gauge strain
nu: 0.2555525676
sigma_c: 149078980.8  # Pa
E_platen: 4.226791749e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 20}
peak_force: 292715.8943  # N
peak_strain: 0.004433553982
particles: 4828
bonds: 28582
slit_bonds: 22910
coordination_number: 2.349627175
broken_bonds: {tensile: 1914, shear: 182}
steps: 61561
dt: 1.075226447e-07  # s
dt_critical: 1.194696053e-07  # s
wall_seconds: 98.04875863
setup_seconds: 2.883481238
particle_steps_per_second: 3031313.32
neighbour_rebuilds: 30
stop_reason: post_peak
energy: {boundary_work: 76.37166596, initial: 1.916446262e-27, kinetic: 0.07097630232, bonds: 6.530972614, contacts: 31.42884358, damping: 6.929264262, friction: 29.53680127, broken_bonds: 1.80893861, balance_error: -0.0008624838984}  # J; balance_error: (sum - work) / work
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
  residual_stress: 44456990.72  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.865885293
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1016_ucs_curve.csv
  curve_png: seed1016_ucs_curve.png
  breaks_csv: seed1016_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:32:43Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
