test: brazilian
config: <calibration>
sigma_t: 7166339.085  # Pa, 2F/(pi D t)
first_breaks_radius: 0.6887416765  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.3240740741  # share within R/2; uniform = 0.25
peak_force: 14071.07389  # N
peak_strain: 0.00354821238
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 340, shear: 80}
steps: 11017
dt: 3.284239916e-07  # s
dt_critical: 3.649155462e-07  # s
wall_seconds: 1.369027225
setup_seconds: 0.003125554
particle_steps_per_second: 9688973.132
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.334202036, initial: 0, kinetic: 0.00497493949, bonds: 0.3615106342, contacts: 0.1624450916, damping: 0.4498178638, friction: 0.1781516909, broken_bonds: 0.1786529715, balance_error: 0.001012706921}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 89253309.09  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.901408451  # neighbours per sphere within 0.1 x their mean radius, over the 142 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7387608982  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:40Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
