test: brazilian
config: <calibration>
sigma_t: 6883089.955  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.7464922685  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.06060606061  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.53115727  # share within R/2; uniform = 0.25
peak_force: 14073.85624  # N
peak_strain: 0.004172666683
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 632, shear: 0}
steps: 15211
dt: 3.363933981e-07  # s
dt_critical: 3.737704423e-07  # s
wall_seconds: 3.367661736
setup_seconds: 0.002828471
particle_steps_per_second: 5438207.705
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.577173817, initial: 7.633223394e-29, kinetic: 0.008629472209, bonds: 0.5436802746, contacts: 0.1360852486, damping: 0.6823888015, friction: 0.0176983389, broken_bonds: 0.189895822, balance_error: 0.0007634798996}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3860261053
  mean_overlap: 0.009470145473
  max_overlap: 0.04451612685
  residual_stress: 134656708.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.172661871  # neighbours per sphere within 0.1 x their mean radius, over the 139 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6308847292  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:50:45Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
