test: brazilian
config: <calibration>
sigma_t: 6089279.557  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.7999907439  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5151515152  # share within R/2; uniform = 0.25
peak_force: 12450.75186  # N
peak_strain: 0.002706808066
particles: 1204
bonds: 4152
coordination_number: 6.897009967
broken_bonds: {tensile: 404, shear: 0}
steps: 11215
dt: 3.166348882e-07  # s
dt_critical: 3.518165424e-07  # s
wall_seconds: 1.494441909
setup_seconds: 0.00284422
particle_steps_per_second: 9035386.333
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 0.9445613643, initial: 0, kinetic: 0.000130758341, bonds: 0.4461014124, contacts: 0.08435195873, damping: 0.313920306, friction: 0.005265591965, broken_bonds: 0.09572471303, balance_error: 0.0009881583639}  # J; balance_error: (sum - work) / work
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
  residual_stress: 92416183.08  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.104895105  # neighbours per sphere within 0.1 x their mean radius, over the 143 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6308847292  # 1/s
files:
  curve_csv: seed1006_brazilian_curve.csv
  curve_png: seed1006_brazilian_curve.png
  breaks_csv: seed1006_brazilian_breaks.csv
  breaks_png: seed1006_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:51:17Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
