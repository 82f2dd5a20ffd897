test: brazilian
config: <calibration>
sigma_t: 5732823.493  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.8097105908  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.3417721519  # share within R/2; uniform = 0.25
peak_force: 11721.90603  # N
peak_strain: 0.00387441672
particles: 1204
bonds: 4228
coordination_number: 7.023255814
broken_bonds: {tensile: 467, shear: 0}
steps: 13681
dt: 3.271480045e-07  # s
dt_critical: 3.634977828e-07  # s
wall_seconds: 1.812992892
setup_seconds: 0.002787653
particle_steps_per_second: 9085487.358
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 1.256644346, initial: 0, kinetic: 0.00498772334, bonds: 0.3612734542, contacts: 0.1102122009, damping: 0.5986646227, friction: 0.06272216677, broken_bonds: 0.1196043878, balance_error: 0.0006526983093}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3847885768
  mean_overlap: 0.01101227702
  max_overlap: 0.0524507525
  residual_stress: 156946029.1  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.19047619  # neighbours per sphere within 0.1 x their mean radius, over the 147 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6308847292  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:51:10Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
