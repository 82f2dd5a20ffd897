test: brazilian
config: <calibration>
sigma_t: 6981620.501  # Pa, 2F/(pi D t)
first_breaks_radius: 0.787278717  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4045801527  # share within R/2; uniform = 0.25
peak_force: 13708.3798  # N
peak_strain: 0.003345804867
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 246, shear: 54}
steps: 17601
dt: 1.989081049e-07  # s
dt_critical: 2.210090054e-07  # s
wall_seconds: 2.19859249
setup_seconds: 0.00205682
particle_steps_per_second: 9638713.903
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 1.102757477, initial: 1.106464756e-28, kinetic: 0.0009245604482, bonds: 0.388081718, contacts: 0.1701104436, damping: 0.3127065789, friction: 0.1085989528, broken_bonds: 0.1227325439, balance_error: 0.0003602975208}  # J; balance_error: (sum - work) / work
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
  residual_stress: 203746747.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7722821669  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 66c35e2-dirty
  date: 2026-12-23T17:15:48Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
