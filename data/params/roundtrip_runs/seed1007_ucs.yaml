test: ucs
config: <calibration>
E: 1.879773076e+10  # Pa, gauge strain
nu: 0.2119228987
sigma_c: 35121305.5  # Pa
E_platen: 1.793899274e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 68960.52211  # N
peak_strain: 0.002130579154
particles: 4828
bonds: 16897
coordination_number: 6.99958575
broken_bonds: {tensile: 1659, shear: 544}
steps: 20736
dt: 1.99479319e-07  # s
dt_critical: 2.216436878e-07  # s
wall_seconds: 10.08256186
setup_seconds: 0.006916395
particle_steps_per_second: 9929362.141
neighbour_rebuilds: 16
stop_reason: post_peak
energy: {boundary_work: 8.953092721, initial: 0, kinetic: 0.01359327599, bonds: 3.85725709, contacts: 0.5926212802, damping: 2.509077533, friction: 0.9704658341, broken_bonds: 1.012098127, balance_error: 0.0002256671756}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3951547247
  mean_overlap: 0.0002961054734
  max_overlap: 0.001807906303
  residual_stress: 3542261.34  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861833207  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:38Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
