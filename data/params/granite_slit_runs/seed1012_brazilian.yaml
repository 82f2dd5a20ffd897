test: brazilian
config: <calibration>
sigma_t: 7924512.694  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3366649966  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.7391304348  # share within R/2; uniform = 0.25
peak_force: 15559.74429  # N
peak_strain: 0.00239898354
particles: 1204
bonds: 6673
slit_bonds: 5327
coordination_number: 2.235880399
broken_bonds: {tensile: 127, shear: 1}
steps: 41173
dt: 1.12447293e-07  # s
dt_critical: 1.249414366e-07  # s
wall_seconds: 13.82156571
setup_seconds: 0.754714891
particle_steps_per_second: 3586590.191
neighbour_rebuilds: 16
stop_reason: post_peak
energy: {boundary_work: 3.086119743, initial: 8.517538943e-30, kinetic: 0.003220065825, bonds: 0.1645903862, contacts: 0.8430715292, damping: 0.5498683189, friction: 1.464282607, broken_bonds: 0.05782589664, balance_error: -0.001056647063}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1012
  porosity: 0.4019549054
  mean_overlap: 0.002983113007
  max_overlap: 0.01383097322
  residual_stress: 38363059.97  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.748643624
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.019722224  # 1/s
files:
  curve_csv: seed1012_brazilian_curve.csv
  curve_png: seed1012_brazilian_curve.png
  breaks_csv: seed1012_brazilian_breaks.csv
  breaks_png: seed1012_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:26:50Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
