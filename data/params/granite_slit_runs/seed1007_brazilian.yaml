test: brazilian
config: <calibration>
sigma_t: 10596480.91  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3215951758  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.7  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5242718447  # share within R/2; uniform = 0.25
peak_force: 20806.14161  # N
peak_strain: 0.005012976011
particles: 1204
bonds: 6739
slit_bonds: 5400
coordination_number: 2.224252492
broken_bonds: {tensile: 171, shear: 5}
steps: 42751
dt: 1.084931109e-07  # s
dt_critical: 1.20547901e-07  # s
wall_seconds: 10.1900246
setup_seconds: 0.648808806
particle_steps_per_second: 5051234.518
neighbour_rebuilds: 13
stop_reason: post_peak
energy: {boundary_work: 4.400929518, initial: 0, kinetic: 0.002693843162, bonds: 0.2253208565, contacts: 1.148183417, damping: 0.8266116431, friction: 2.095345956, broken_bonds: 0.1009693646, balance_error: -0.0004100129768}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3940108307
  mean_overlap: 0.00617933747
  max_overlap: 0.0282075697
  residual_stress: 84577992.56  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.643776807
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1007_brazilian_curve.csv
  curve_png: seed1007_brazilian_curve.png
  breaks_csv: seed1007_brazilian_breaks.csv
  breaks_png: seed1007_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:20:05Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
