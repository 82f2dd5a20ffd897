test: brazilian
config: <calibration>
sigma_t: 7356606.281  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7907089624  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.05555555556  # share within R/2; uniform = 0.25
peak_force: 14444.66266  # N
peak_strain: 0.003044830607
particles: 1204
bonds: 4152
coordination_number: 6.897009967
broken_bonds: {tensile: 279, shear: 158}
steps: 9121
dt: 3.164411053e-07  # s
dt_critical: 3.516012282e-07  # s
wall_seconds: 1.526537468
setup_seconds: 0.59163837
particle_steps_per_second: 7193851.596
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.407556394, initial: 0, kinetic: 0.009981694677, bonds: 0.355909414, contacts: 0.1862197568, damping: 0.4578025903, friction: 0.2360290567, broken_bonds: 0.1625781034, balance_error: 0.0006850323056}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3938474872
  mean_overlap: 0.006849583576
  max_overlap: 0.03303617497
  residual_stress: 92529405.76  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.588523399
  from_cache: false
  bulk_coordination: 8.104895105  # neighbours per sphere within 0.1 x their mean radius, over the 143 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8220305545  # 1/s
files:
  curve_csv: seed1006_brazilian_curve.csv
  curve_png: seed1006_brazilian_curve.png
  breaks_csv: seed1006_brazilian_breaks.csv
  breaks_png: seed1006_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:17:09Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
