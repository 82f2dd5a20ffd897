test: brazilian
config: <calibration>
sigma_t: 12961046.17  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2933512994  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8095238095  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4380952381  # share within R/2; uniform = 0.25
peak_force: 25448.95465  # N
peak_strain: 0.01107124137
particles: 1204
bonds: 6739
slit_bonds: 4726
coordination_number: 3.343853821
broken_bonds: {tensile: 282, shear: 27}
steps: 32845
dt: 1.879471491e-07  # s
dt_critical: 2.088301657e-07  # s
wall_seconds: 7.846327029
setup_seconds: 0.004345319
particle_steps_per_second: 5039986.207
neighbour_rebuilds: 22
stop_reason: post_peak
energy: {boundary_work: 10.37610306, initial: 0, kinetic: 0.01357992665, bonds: 1.025533341, contacts: 3.013618311, damping: 1.968726718, friction: 3.887895925, broken_bonds: 0.4592605651, balance_error: -0.0007216850062}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3940108307
  mean_overlap: 0.00617933747
  max_overlap: 0.0282075697
  residual_stress: 31637787.19  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1007_brazilian_curve.csv
  curve_png: seed1007_brazilian_curve.png
  breaks_csv: seed1007_brazilian_breaks.csv
  breaks_png: seed1007_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:32:29Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
