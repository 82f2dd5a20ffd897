test: brazilian
config: <calibration>
sigma_t: 10922145.08  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2981032198  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.9411764706  # share within R/2; uniform = 0.25
peak_force: 21445.58171  # N
peak_strain: 0.005424542112
particles: 1204
bonds: 6751
slit_bonds: 4710
coordination_number: 3.390365449
broken_bonds: {tensile: 267, shear: 23}
steps: 30619
dt: 1.91371601e-07  # s
dt_critical: 2.126351122e-07  # s
wall_seconds: 7.155313924
setup_seconds: 0.633772148
particle_steps_per_second: 5152153.545
neighbour_rebuilds: 109
stop_reason: post_peak
energy: {boundary_work: 9.478204575, initial: 5.398469785e-29, kinetic: 0.05070150605, bonds: 0.7548608275, contacts: 2.756124115, damping: 1.974847481, friction: 3.523582561, broken_bonds: 0.4068590351, balance_error: -0.001184723284}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3938474872
  mean_overlap: 0.006849583576
  max_overlap: 0.03303617497
  residual_stress: 34602248.29  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.631118395
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.595162864  # 1/s
files:
  curve_csv: seed1006_brazilian_curve.csv
  curve_png: seed1006_brazilian_curve.png
  breaks_csv: seed1006_brazilian_breaks.csv
  breaks_png: seed1006_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:32:31Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
