test: brazilian
config: <calibration>
sigma_t: 6518126.793  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8204955619  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.09166666667  # share within R/2; uniform = 0.25
peak_force: 12798.31203  # N
peak_strain: 0.003571512533
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 184, shear: 84}
steps: 17921
dt: 2.046708201e-07  # s
dt_critical: 2.274120224e-07  # s
wall_seconds: 2.171673176
setup_seconds: 0.002157782
particle_steps_per_second: 9935603.68
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 1.354716866, initial: 7.657029264e-29, kinetic: 0.00137879391, bonds: 0.3452282771, contacts: 0.2829117326, damping: 0.419429591, friction: 0.1716364277, broken_bonds: 0.1345321281, balance_error: 0.0002953267183}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3860261053
  mean_overlap: 0.009470145473
  max_overlap: 0.04451612685
  residual_stress: 135076664.3  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7723666414  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 80877b2-dirty
  date: 2026-12-23T20:37:05Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
