test: ucs
config: <calibration>
E: 2.026079641e+10  # Pa, gauge strain
nu: 0.2058130004
sigma_c: 36136365.41  # Pa
E_platen: 1.741083203e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 20}
peak_force: 70953.58759  # N
peak_strain: 0.002529013856
particles: 4828
bonds: 17377
coordination_number: 7.198425849
broken_bonds: {tensile: 1460, shear: 542}
steps: 25202
dt: 2.0004262e-07  # s
dt_critical: 2.222695778e-07  # s
wall_seconds: 12.4424228
setup_seconds: 0.006535082
particle_steps_per_second: 9779064.57
neighbour_rebuilds: 21
stop_reason: post_peak
energy: {boundary_work: 9.244009376, initial: 0, kinetic: 0.02439313899, bonds: 3.78654912, contacts: 0.7656747305, damping: 2.672485883, friction: 1.040070723, broken_bonds: 0.9554766297, balance_error: 6.93257766e-05}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3856780634
  mean_overlap: 0.002724906962
  max_overlap: 0.01517647575
  residual_stress: 37281454.31  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3861410834  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:16:01Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
