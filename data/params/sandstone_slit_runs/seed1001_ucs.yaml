test: ucs
config: <calibration>
E: 1.877113382e+10  # Pa, gauge strain
nu: 0.2332608745
sigma_c: 129103832.4  # Pa
E_platen: 1.619537185e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 39}
peak_force: 253494.7821  # N
peak_strain: 0.00903451564
particles: 4828
bonds: 28523
slit_bonds: 20046
coordination_number: 3.511599006
broken_bonds: {tensile: 2291, shear: 662}
steps: 94876
dt: 1.812247773e-07  # s
dt_critical: 2.013608637e-07  # s
wall_seconds: 88.29977267
setup_seconds: 0.015714395
particle_steps_per_second: 5187570.864
neighbour_rebuilds: 287
stop_reason: post_peak
energy: {boundary_work: 138.4628465, initial: 0, kinetic: 0.1064667931, bonds: 16.46435668, contacts: 57.06746514, damping: 14.70978504, friction: 43.48359741, broken_bonds: 6.511310482, balance_error: -0.0008656830656}  # J; balance_error: (sum - work) / work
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
  residual_stress: 10654205.67  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:26:31Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
