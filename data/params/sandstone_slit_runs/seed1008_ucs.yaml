test: ucs
config: <calibration>
E: 1.869800493e+10  # Pa, gauge strain
nu: 0.2309416625
sigma_c: 131363683.4  # Pa
E_platen: 1.598411352e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 45}
peak_force: 257931.9892  # N
peak_strain: 0.00926929231
particles: 4828
bonds: 28474
slit_bonds: 19901
coordination_number: 3.551367026
broken_bonds: {tensile: 2639, shear: 806}
steps: 49729
dt: 1.869219768e-07  # s
dt_critical: 2.076910853e-07  # s
wall_seconds: 66.94770847
setup_seconds: 2.036105017
particle_steps_per_second: 3586255.863
neighbour_rebuilds: 185
stop_reason: post_peak
energy: {boundary_work: 149.8908394, initial: 3.501066434e-28, kinetic: 0.1630880052, bonds: 16.32626678, contacts: 61.24887869, damping: 16.91190752, friction: 47.47315816, broken_bonds: 7.621223937, balance_error: -0.0009761521604}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.3895395575
  mean_overlap: 0.001314415842
  max_overlap: 0.007156735527
  residual_stress: 6515038.325  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.027473813
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7975814321  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:34:18Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
