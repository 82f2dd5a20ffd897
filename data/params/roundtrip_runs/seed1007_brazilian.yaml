test: brazilian
config: <calibration>
sigma_t: 7360318.057  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7695032051  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.09090909091  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.3529411765  # share within R/2; uniform = 0.25
peak_force: 14451.95071  # N
peak_strain: 0.003163268997
particles: 1204
bonds: 4154
coordination_number: 6.900332226
broken_bonds: {tensile: 269, shear: 89}
steps: 7831
dt: 3.326241165e-07  # s
dt_critical: 3.695823517e-07  # s
wall_seconds: 1.667081398
setup_seconds: 0.984790679
particle_steps_per_second: 5655707.041
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.135341895, initial: 1.358680027e-28, kinetic: 0.0006727473827, bonds: 0.4129555783, contacts: 0.1513934012, damping: 0.3051234866, friction: 0.1413207203, broken_bonds: 0.1252163458, balance_error: 0.0011806003}  # J; balance_error: (sum - work) / work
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
  residual_stress: 84321913.58  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.977473252
  from_cache: false
  bulk_coordination: 7.960264901  # neighbours per sphere within 0.1 x their mean radius, over the 151 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8220305545  # 1/s
files:
  curve_csv: seed1007_brazilian_curve.csv
  curve_png: seed1007_brazilian_curve.png
  breaks_csv: seed1007_brazilian_breaks.csv
  breaks_png: seed1007_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:17:14Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
