test: brazilian
config: <calibration>
sigma_t: 6425637.551  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.7673615856  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.04347826087  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5  # share within R/2; uniform = 0.25
peak_force: 13138.50316  # N
peak_strain: 0.003721345773
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 487, shear: 15}
steps: 13111
dt: 3.366977259e-07  # s
dt_critical: 3.741085843e-07  # s
wall_seconds: 2.542881933
setup_seconds: 0.003337321
particle_steps_per_second: 6207777.009
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.357672076, initial: 7.643910975e-29, kinetic: 0.001128076849, bonds: 0.5070123758, contacts: 0.1591085093, damping: 0.447274321, friction: 0.09166317517, broken_bonds: 0.1527647705, balance_error: 0.000942165938}  # J; balance_error: (sum - work) / work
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
  residual_stress: 134845246.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.172661871  # neighbours per sphere within 0.1 x their mean radius, over the 139 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6557890826  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:42:54Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
