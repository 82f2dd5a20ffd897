test: brazilian
config: <calibration>
sigma_t: 6398915.324  # Pa, 2F/(pi D t)
first_breaks_radius: 0.8435274111  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.1463414634  # share within R/2; uniform = 0.25
peak_force: 12564.24086  # N
peak_strain: 0.002933209894
particles: 1204
bonds: 4286
coordination_number: 7.119601329
broken_bonds: {tensile: 275, shear: 46}
steps: 10507
dt: 3.340010662e-07  # s
dt_critical: 3.711122958e-07  # s
wall_seconds: 1.326064687
setup_seconds: 0.002953899
particle_steps_per_second: 9539827.223
neighbour_rebuilds: 2
stop_reason: post_peak
energy: {boundary_work: 0.9961157506, initial: 1.105826725e-28, kinetic: 0.004206077839, bonds: 0.2986175401, contacts: 0.1344142317, damping: 0.3358060658, friction: 0.09926644532, broken_bonds: 0.1243826588, balance_error: 0.0005795200086}  # J; balance_error: (sum - work) / work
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
  residual_stress: 203629259.2  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.089041096  # neighbours per sphere within 0.1 x their mean radius, over the 146 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7387608982  # 1/s
files:
  curve_csv: seed1002_brazilian_curve.csv
  curve_png: seed1002_brazilian_curve.png
  breaks_csv: seed1002_brazilian_breaks.csv
  breaks_png: seed1002_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:33Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
