test: brazilian
config: <calibration>
sigma_t: 6399057.402  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8719236354  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.01960784314  # share within R/2; uniform = 0.25
peak_force: 12564.51983  # N
peak_strain: 0.003152931064
particles: 1204
bonds: 4210
coordination_number: 6.993355482
broken_bonds: {tensile: 91, shear: 68}
steps: 11422
dt: 2.044133279e-07  # s
dt_critical: 2.271259199e-07  # s
wall_seconds: 2.357858158
setup_seconds: 0.003001692
particle_steps_per_second: 5832449.231
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 1.029488307, initial: 7.67633199e-29, kinetic: 0.006450483766, bonds: 0.2871356328, contacts: 0.2153053666, damping: 0.3246391012, friction: 0.1086548974, broken_bonds: 0.08777085029, balance_error: 0.0004546190273}  # J; balance_error: (sum - work) / work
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
  residual_stress: 135417181.2  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8613555037  # 1/s
files:
  curve_csv: seed1001_brazilian_curve.csv
  curve_png: seed1001_brazilian_curve.png
  breaks_csv: seed1001_brazilian_breaks.csv
  breaks_png: seed1001_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: a650db6
  date: 2026-12-15T06:44:39Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
