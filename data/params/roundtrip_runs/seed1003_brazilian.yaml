test: brazilian
config: <calibration>
sigma_t: 7237806.809  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8100365719  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.1034482759  # share within R/2; uniform = 0.25
peak_force: 14211.40044  # N
peak_strain: 0.003612705764
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 180, shear: 108}
steps: 8650
dt: 3.287063813e-07  # s
dt_critical: 3.652293126e-07  # s
wall_seconds: 1.61318157
setup_seconds: 0.006993304
particle_steps_per_second: 6455937.877
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 1.196136718, initial: 0, kinetic: 0.001867894612, bonds: 0.350892641, contacts: 0.2584782174, damping: 0.3222755954, friction: 0.162561255, broken_bonds: 0.1010335095, balance_error: 0.0008129465464}  # J; balance_error: (sum - work) / work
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
  residual_stress: 89100020.96  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.901408451  # neighbours per sphere within 0.1 x their mean radius, over the 142 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8220305545  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:16:56Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
