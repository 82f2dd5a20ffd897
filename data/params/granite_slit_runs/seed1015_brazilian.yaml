test: brazilian
config: <calibration>
sigma_t: 8114672.673  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3709374096  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6666666667  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4395604396  # share within R/2; uniform = 0.25
peak_force: 15933.12254  # N
peak_strain: 0.004628726179
particles: 1204
bonds: 6717
slit_bonds: 5362
coordination_number: 2.250830565
broken_bonds: {tensile: 141, shear: 1}
steps: 34885
dt: 1.073851356e-07  # s
dt_critical: 1.193168174e-07  # s
wall_seconds: 11.81115427
setup_seconds: 0.780972468
particle_steps_per_second: 3556091.051
neighbour_rebuilds: 11
stop_reason: post_peak
energy: {boundary_work: 2.580288472, initial: 1.703507789e-29, kinetic: 0.002035054332, bonds: 0.1456931169, contacts: 0.6910932672, damping: 0.5075006157, friction: 1.165912814, broken_bonds: 0.06541660461, balance_error: -0.001021978313}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1015
  porosity: 0.3995078994
  mean_overlap: 0.004103213297
  max_overlap: 0.0186133612
  residual_stress: 54164772.18  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.774705007
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1015_brazilian_curve.csv
  curve_png: seed1015_brazilian_curve.png
  breaks_csv: seed1015_brazilian_breaks.csv
  breaks_png: seed1015_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:31:38Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
