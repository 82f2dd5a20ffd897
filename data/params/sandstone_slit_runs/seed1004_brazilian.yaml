test: brazilian
config: <calibration>
sigma_t: 10808777.72  # Pa, 2F/(pi D t)
first_breaks_radius: 0.384831545  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8571428571  # share within R/2; uniform = 0.25
peak_force: 21222.98543  # N
peak_strain: 0.006665955168
particles: 1204
bonds: 6741
slit_bonds: 4767
coordination_number: 3.279069767
broken_bonds: {tensile: 247, shear: 13}
steps: 29931
dt: 1.930105025e-07  # s
dt_critical: 2.144561139e-07  # s
wall_seconds: 7.387661287
setup_seconds: 0.702459029
particle_steps_per_second: 4877988.121
neighbour_rebuilds: 29
stop_reason: post_peak
energy: {boundary_work: 8.399222939, initial: 4.1282416e-29, kinetic: 0.01485798864, bonds: 0.7156292871, contacts: 2.096112449, damping: 1.589737868, friction: 3.648459875, broken_bonds: 0.3227636527, balance_error: -0.001388440141}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3909324504
  mean_overlap: 0.008926129616
  max_overlap: 0.04702194965
  residual_stress: 47550942.18  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.699551186
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.595162864  # 1/s
files:
  curve_csv: seed1004_brazilian_curve.csv
  curve_png: seed1004_brazilian_curve.png
  breaks_csv: seed1004_brazilian_breaks.csv
  breaks_png: seed1004_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:30:34Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
