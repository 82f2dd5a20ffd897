test: brazilian
config: <calibration>
sigma_t: 14139396.76  # Pa, 2F/(pi D t)
first_breaks_radius: 0.3927858821  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.7647058824  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5229885057  # share within R/2; uniform = 0.25
peak_force: 27762.64061  # N
peak_strain: 0.01091000877
particles: 1204
bonds: 6738
slit_bonds: 4707
coordination_number: 3.373754153
broken_bonds: {tensile: 308, shear: 33}
steps: 33746
dt: 1.85537914e-07  # s
dt_critical: 2.061532378e-07  # s
wall_seconds: 8.683797079
setup_seconds: 0.004047091
particle_steps_per_second: 4678850.004
neighbour_rebuilds: 81
stop_reason: post_peak
energy: {boundary_work: 11.28081848, initial: 1.035490732e-29, kinetic: 0.01062517075, bonds: 0.9452413675, contacts: 3.373733129, damping: 2.010770783, friction: 4.399086029, broken_bonds: 0.5279525442, balance_error: -0.001188695415}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 33430544.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:28:53Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
