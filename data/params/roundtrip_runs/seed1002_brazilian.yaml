test: brazilian
config: <calibration>
sigma_t: 6787771.878  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8326655605  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.08  # share within R/2; uniform = 0.25
peak_force: 13327.75892  # N
peak_strain: 0.003073508203
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 229, shear: 89}
steps: 16061
dt: 1.986982199e-07  # s
dt_critical: 2.207757999e-07  # s
wall_seconds: 3.343332767
setup_seconds: 0.003130215
particle_steps_per_second: 5783882.535
neighbour_rebuilds: 1
stop_reason: post_peak
energy: {boundary_work: 1.171802905, initial: 1.10880351e-28, kinetic: 0.003810471435, bonds: 0.3369222122, contacts: 0.1641912433, damping: 0.3883528567, friction: 0.124471355, broken_bonds: 0.1544195296, balance_error: 0.000311283399}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3819420795
  mean_overlap: 0.01375776405
  max_overlap: 0.06039988495
  residual_stress: 204177410.6  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8613555037  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: a650db6
  date: 2026-12-15T06:44:43Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
