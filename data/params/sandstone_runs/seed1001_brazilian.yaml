test: brazilian
config: <calibration>
sigma_t: 16303481.71  # Pa, 2F/(pi D t)
first_breaks_radius: 0.5673140666  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.3333333333  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5479452055  # share within R/2; uniform = 0.25
peak_force: 32011.81147  # N
peak_strain: 0.008654065042
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 592, shear: 0}
steps: 43293
dt: 1.963057222e-07  # s
dt_critical: 2.181174691e-07  # s
wall_seconds: 11.43017189
setup_seconds: 0.005067795
particle_steps_per_second: 4560278.927
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 7.937260432, initial: 3.779369285e-29, kinetic: 0.023429321, bonds: 3.19656554, contacts: 0.5376037881, damping: 3.215800114, friction: 0.03452226912, broken_bonds: 0.9338527062, balance_error: 0.0005686225983}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3860261053
  mean_overlap: 0.009470145473
  max_overlap: 0.04451612685
  residual_stress: 141186421  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8017719619  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: b8e176d
  date: 2026-12-15T02:34:53Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
