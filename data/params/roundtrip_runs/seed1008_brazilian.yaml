test: brazilian
config: <calibration>
sigma_t: 7085486.578  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7893553311  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.253164557  # share within R/2; uniform = 0.25
peak_force: 13912.32037  # N
peak_strain: 0.004090239108
particles: 1204
bonds: 4184
coordination_number: 6.950166113
broken_bonds: {tensile: 263, shear: 124}
steps: 11161
dt: 3.210919913e-07  # s
dt_critical: 3.567688792e-07  # s
wall_seconds: 1.421843405
setup_seconds: 0.605996288
particle_steps_per_second: 9451001.392
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 1.393437626, initial: 0, kinetic: 0.003928980559, bonds: 0.3279528418, contacts: 0.1960811093, damping: 0.4250437845, friction: 0.3054598294, broken_bonds: 0.135450334, balance_error: 0.0003439361597}  # J; balance_error: (sum - work) / work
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
  residual_stress: 133678545.5  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.602838035
  from_cache: false
  bulk_coordination: 8.034722222  # neighbours per sphere within 0.1 x their mean radius, over the 144 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8220305545  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:17:18Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
