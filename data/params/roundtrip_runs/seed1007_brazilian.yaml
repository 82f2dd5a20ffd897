test: brazilian
config: <calibration>
sigma_t: 6179270.972  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.72238573  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4716981132  # share within R/2; uniform = 0.25
peak_force: 12634.75734  # N
peak_strain: 0.002783277412
particles: 1204
bonds: 4154
coordination_number: 6.900332226
broken_bonds: {tensile: 488, shear: 0}
steps: 12403
dt: 3.333561077e-07  # s
dt_critical: 3.703956752e-07  # s
wall_seconds: 1.644287301
setup_seconds: 0.00278626
particle_steps_per_second: 9081875.163
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.046100805, initial: 1.357017492e-28, kinetic: 0.001973517081, bonds: 0.4584676657, contacts: 0.08717064025, damping: 0.3732934492, friction: 0.007983341075, broken_bonds: 0.1182329005, balance_error: 0.0009757272133}  # J; balance_error: (sum - work) / work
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
  residual_stress: 84218733.92  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.960264901  # neighbours per sphere within 0.1 x their mean radius, over the 151 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6308847292  # 1/s
files:
  curve_csv: seed1007_brazilian_curve.csv
  curve_png: seed1007_brazilian_curve.png
  breaks_csv: seed1007_brazilian_breaks.csv
  breaks_png: seed1007_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:51:24Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
