test: brazilian
config: <calibration>
sigma_t: 11945553.5  # Pa, 2F/(pi D t)
first_breaks_radius: 0.2916476941  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.9047619048  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.4279069767  # share within R/2; uniform = 0.25
peak_force: 23455.03945  # N
peak_strain: 0.01079274459
particles: 1204
bonds: 6785
slit_bonds: 4764
coordination_number: 3.357142857
broken_bonds: {tensile: 278, shear: 16}
steps: 28306
dt: 1.864686008e-07  # s
dt_critical: 2.071873342e-07  # s
wall_seconds: 7.920483735
setup_seconds: 0.655069544
particle_steps_per_second: 4302821.032
neighbour_rebuilds: 22
stop_reason: post_peak
energy: {boundary_work: 8.959972464, initial: 0, kinetic: 0.01023068647, bonds: 0.8146913078, contacts: 2.520019948, damping: 1.832456631, friction: 3.38871271, broken_bonds: 0.3832072318, balance_error: -0.001189060561}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.388578342
  mean_overlap: 0.009575515293
  max_overlap: 0.0467618772
  residual_stress: 50093467.7  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.651537825
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1008_brazilian_curve.csv
  curve_png: seed1008_brazilian_curve.png
  breaks_csv: seed1008_brazilian_breaks.csv
  breaks_png: seed1008_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:20:53Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
