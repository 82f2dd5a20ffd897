test: brazilian
config: <calibration>
sigma_t: 11089272.93  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3636346067  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.625  # share within R/2; uniform = 0.25
peak_force: 21773.73647  # N
peak_strain: 0.005671168179
particles: 1204
bonds: 6751
slit_bonds: 4710
coordination_number: 3.390365449
broken_bonds: {tensile: 193, shear: 6}
steps: 36573
dt: 1.908152989e-07  # s
dt_critical: 2.120169988e-07  # s
wall_seconds: 7.010666174
setup_seconds: 0.004502302
particle_steps_per_second: 6280985.417
neighbour_rebuilds: 11
stop_reason: post_peak
energy: {boundary_work: 6.185940808, initial: 5.418647042e-29, kinetic: 0.004054375134, bonds: 0.6249765158, contacts: 2.040023371, damping: 1.066124454, friction: 2.191068522, broken_bonds: 0.2515271527, balance_error: -0.001320157854}  # J; balance_error: (sum - work) / work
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
  residual_stress: 34731577.24  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7983431979  # 1/s
files:
  curve_csv: seed1006_brazilian_curve.csv
  curve_png: seed1006_brazilian_curve.png
  breaks_csv: seed1006_brazilian_breaks.csv
  breaks_png: seed1006_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:31:33Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
