test: brazilian
config: <calibration>
sigma_t: 6793183.429  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.7058805303  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.07692307692  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4846153846  # share within R/2; uniform = 0.25
peak_force: 13890.02434  # N
peak_strain: 0.003433171966
particles: 1204
bonds: 4184
coordination_number: 6.950166113
broken_bonds: {tensile: 394, shear: 6}
steps: 12052
dt: 3.21577636e-07  # s
dt_critical: 3.573084844e-07  # s
wall_seconds: 1.877945159
setup_seconds: 0.003396573
particle_steps_per_second: 7726853.966
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.096467426, initial: 0, kinetic: 0.001619261462, bonds: 0.438338261, contacts: 0.1546391931, damping: 0.3494815302, friction: 0.05513385893, broken_bonds: 0.09816527509, balance_error: 0.0008298961515}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.388578342
  mean_overlap: 0.009575515293
  max_overlap: 0.0467618772
  residual_stress: 133701910.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.034722222  # neighbours per sphere within 0.1 x their mean radius, over the 144 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6557890826  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:46Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
