test: brazilian
config: <calibration>
sigma_t: 7057684.861  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7409212151  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.3134328358  # share within R/2; uniform = 0.25
peak_force: 13857.73182  # N
peak_strain: 0.002918737542
particles: 1204
bonds: 4154
coordination_number: 6.900332226
broken_bonds: {tensile: 343, shear: 41}
steps: 9181
dt: 3.328658823e-07  # s
dt_critical: 3.698509804e-07  # s
wall_seconds: 1.145656454
setup_seconds: 0.002849993
particle_steps_per_second: 9648550.367
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.066332771, initial: 1.361017507e-28, kinetic: 0.001299839584, bonds: 0.4275518637, contacts: 0.1249589466, damping: 0.3221587335, friction: 0.05607864022, broken_bonds: 0.1352519957, balance_error: 0.0009070789638}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3940108307
  mean_overlap: 0.00617933747
  max_overlap: 0.0282075697
  residual_stress: 84466981.43  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.960264901  # neighbours per sphere within 0.1 x their mean radius, over the 151 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7387608982  # 1/s
files:
  curve_csv: seed1007_brazilian_curve.csv
  curve_png: seed1007_brazilian_curve.png
  breaks_csv: seed1007_brazilian_breaks.csv
  breaks_png: seed1007_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:57Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
