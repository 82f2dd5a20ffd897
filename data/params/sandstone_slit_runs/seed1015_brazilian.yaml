test: brazilian
config: <calibration>
sigma_t: 10098819.49  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2586483144  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.7727272727  # share within R/2; uniform = 0.25
peak_force: 19828.9857  # N
peak_strain: 0.005665213873
particles: 1204
bonds: 6717
slit_bonds: 4698
coordination_number: 3.353820598
broken_bonds: {tensile: 160, shear: 5}
steps: 36121
dt: 1.860765056e-07  # s
dt_critical: 2.067516729e-07  # s
wall_seconds: 6.936449143
setup_seconds: 0.004169958
particle_steps_per_second: 6269732.986
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 4.429398532, initial: 6.374878873e-30, kinetic: 0.003034774237, bonds: 0.6496898326, contacts: 1.556987935, damping: 0.6882739774, friction: 1.311092882, broken_bonds: 0.2149030514, balance_error: -0.001222757438}  # J; balance_error: (sum - work) / work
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
  residual_stress: 20269579.28  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1015_brazilian_curve.csv
  curve_png: seed1015_brazilian_curve.png
  breaks_csv: seed1015_brazilian_breaks.csv
  breaks_png: seed1015_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:42:29Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
