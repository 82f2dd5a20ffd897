test: ucs
config: <calibration>
E: 1.855141553e+10  # Pa, gauge strain
nu: 0.2339246295
sigma_c: 129673848.8  # Pa
E_platen: 1.588466711e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 42}
peak_force: 254614.0066  # N
peak_strain: 0.009354202661
particles: 4828
bonds: 28405
slit_bonds: 19872
coordination_number: 3.534797017
broken_bonds: {tensile: 2500, shear: 728}
steps: 51036
dt: 1.863201693e-07  # s
dt_critical: 2.070224104e-07  # s
wall_seconds: 72.37919021
setup_seconds: 0.012028377
particle_steps_per_second: 3404318.386
neighbour_rebuilds: 373
stop_reason: post_peak
energy: {boundary_work: 149.5558643, initial: 0, kinetic: 0.1463597399, bonds: 16.42847619, contacts: 60.37529075, damping: 16.53024599, friction: 48.77081525, broken_bonds: 7.150830512, balance_error: -0.0009849265954}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1009
  porosity: 0.3928897497
  mean_overlap: 0.0006579488004
  max_overlap: 0.003792527337
  residual_stress: 3180309.487  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1009_ucs_curve.csv
  curve_png: seed1009_ucs_curve.png
  breaks_csv: seed1009_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:34:15Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
