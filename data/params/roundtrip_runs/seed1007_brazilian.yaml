test: brazilian
config: <calibration>
sigma_t: 6450990.366  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.7143332887  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.09090909091  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5  # share within R/2; uniform = 0.25
peak_force: 13190.34207  # N
peak_strain: 0.002874085038
particles: 1204
bonds: 4154
coordination_number: 6.900332226
broken_bonds: {tensile: 409, shear: 2}
steps: 11287
dt: 3.331229799e-07  # s
dt_critical: 3.701366443e-07  # s
wall_seconds: 2.149649313
setup_seconds: 0.003260886
particle_steps_per_second: 6321751.142
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.021388079, initial: 1.358917507e-28, kinetic: 0.0007175300334, bonds: 0.4752527801, contacts: 0.1007847258, damping: 0.3313775689, friction: 0.01168425342, broken_bonds: 0.1023037777, balance_error: 0.0007172171533}  # J; balance_error: (sum - work) / work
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
  residual_stress: 84336651.93  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.960264901  # neighbours per sphere within 0.1 x their mean radius, over the 151 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6557890826  # 1/s
files:
  curve_csv: seed1007_brazilian_curve.csv
  curve_png: seed1007_brazilian_curve.png
  breaks_csv: seed1007_brazilian_breaks.csv
  breaks_png: seed1007_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:45Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
