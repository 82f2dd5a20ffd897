test: brazilian
config: <calibration>
sigma_t: 12240341.21  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2718993102  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8235294118  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5057471264  # share within R/2; uniform = 0.25
peak_force: 24033.85376  # N
peak_strain: 0.009773033078
particles: 1204
bonds: 6760
slit_bonds: 4780
coordination_number: 3.289036545
broken_bonds: {tensile: 263, shear: 14}
steps: 26979
dt: 1.91028544e-07  # s
dt_critical: 2.122539378e-07  # s
wall_seconds: 6.619865418
setup_seconds: 0.003208293
particle_steps_per_second: 4906854.437
neighbour_rebuilds: 18
stop_reason: post_peak
energy: {boundary_work: 8.356809837, initial: 7.168781992e-30, kinetic: 0.008437269897, bonds: 0.8615434654, contacts: 2.676717708, damping: 1.501744279, friction: 2.926238047, broken_bonds: 0.3712560019, balance_error: -0.001301102375}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1016
  porosity: 0.385873254
  mean_overlap: 0.01098337502
  max_overlap: 0.05204041823
  residual_stress: 58902433.08  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1016_brazilian_curve.csv
  curve_png: seed1016_brazilian_curve.png
  breaks_csv: seed1016_brazilian_breaks.csv
  breaks_png: seed1016_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:40:09Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
