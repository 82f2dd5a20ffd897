test: brazilian
config: <calibration>
sigma_t: 11372337.3  # Pa, 2F/(pi D t)
first_breaks_radius: 0.1127408478  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.7666666667  # share within R/2; uniform = 0.25
peak_force: 22329.53208  # N
peak_strain: 0.006731104352
particles: 1204
bonds: 6798
slit_bonds: 4747
coordination_number: 3.406976744
broken_bonds: {tensile: 233, shear: 10}
steps: 24991
dt: 1.87234956e-07  # s
dt_critical: 2.0803884e-07  # s
wall_seconds: 6.367729629
setup_seconds: 0.625735555
particle_steps_per_second: 4725257.785
neighbour_rebuilds: 16
stop_reason: post_peak
energy: {boundary_work: 7.10371687, initial: 3.898097364e-29, kinetic: 0.002073239695, bonds: 0.7897484346, contacts: 2.150815039, damping: 1.392566324, friction: 2.496601761, broken_bonds: 0.3136371504, balance_error: 0.005873696706}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1014
  porosity: 0.3866569969
  mean_overlap: 0.009548119565
  max_overlap: 0.04075230226
  residual_stress: 50522915.31  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.622218575
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1014_brazilian_curve.csv
  curve_png: seed1014_brazilian_curve.png
  breaks_csv: seed1014_brazilian_breaks.csv
  breaks_png: seed1014_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:27:56Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
