test: brazilian
config: <calibration>
sigma_t: 13673473.12  # Pa, 2F/(pi D t)
first_breaks_radius: 0.7134542608  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.08  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5173745174  # share within R/2; uniform = 0.25
peak_force: 26847.80169  # N
peak_strain: 0.003193002697
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 472, shear: 0}
steps: 15289
dt: 1.982499396e-07  # s
dt_critical: 2.202777106e-07  # s
wall_seconds: 1.095212447
setup_seconds: 0.002905668
particle_steps_per_second: 16807657.77
neighbour_rebuilds: 3
stop_reason: post_peak
energy: {boundary_work: 2.08849768, initial: 8.493306205e-29, kinetic: 0.003926218216, bonds: 0.9339086506, contacts: 0.194147804, damping: 0.7244203139, friction: 0.004477721311, broken_bonds: 0.2292872658, balance_error: 0.0007997584178}  # J; balance_error: (sum - work) / work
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
  residual_stress: 274204146.8  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.901408451  # neighbours per sphere within 0.1 x their mean radius, over the 142 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8620126625  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d03da20
  date: 2026-12-24T15:31:42Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
