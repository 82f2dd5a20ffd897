test: brazilian
config: <calibration>
sigma_t: 6658513.338  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7705636053  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.1647058824  # share within R/2; uniform = 0.25
peak_force: 13073.96037  # N
peak_strain: 0.003545477632
particles: 1204
bonds: 4184
coordination_number: 6.950166113
broken_bonds: {tensile: 296, shear: 79}
steps: 12391
dt: 3.208161431e-07  # s
dt_critical: 3.564623812e-07  # s
wall_seconds: 1.532042651
setup_seconds: 0.002710559
particle_steps_per_second: 9737825.504
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 1.344028354, initial: 0, kinetic: 0.002668887023, bonds: 0.3424078304, contacts: 0.1754012909, damping: 0.4736055587, friction: 0.1880411975, broken_bonds: 0.1621063303, balance_error: 0.0001508456456}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.388578342
  mean_overlap: 0.009575515293
  max_overlap: 0.0467618772
  residual_stress: 133908526.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.034722222  # neighbours per sphere within 0.1 x their mean radius, over the 144 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7387608982  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:52:00Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
