test: ucs
config: <calibration>
E: 1.870113996e+10  # Pa, gauge strain
nu: 0.2337385207
sigma_c: 128614813.2  # Pa
E_platen: 1.603573858e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 50}
peak_force: 252534.5953  # N
peak_strain: 0.008921498259
particles: 4828
bonds: 28482
slit_bonds: 20026
coordination_number: 3.502899751
broken_bonds: {tensile: 2479, shear: 660}
steps: 50602
dt: 1.894644229e-07  # s
dt_critical: 2.105160255e-07  # s
wall_seconds: 71.98758732
setup_seconds: 0.012849712
particle_steps_per_second: 3393730.296
neighbour_rebuilds: 196
stop_reason: post_peak
energy: {boundary_work: 148.5708675, initial: 0, kinetic: 0.1860332156, bonds: 16.73250279, contacts: 58.24839336, damping: 16.4604309, friction: 50.06938887, broken_bonds: 6.722678929, balance_error: -0.001019307873}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1010
  porosity: 0.3917783745
  mean_overlap: 0.000936692355
  max_overlap: 0.005880034513
  residual_stress: 4436931.8  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1010_ucs_curve.csv
  curve_png: seed1010_ucs_curve.png
  breaks_csv: seed1010_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:34:28Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
