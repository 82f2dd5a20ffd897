test: brazilian
config: <calibration>
sigma_t: 11192553.12  # Pa, 2F/(pi D t)
first_breaks_radius: 0.1597513168  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 1  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8965517241  # share within R/2; uniform = 0.25
peak_force: 21976.52665  # N
peak_strain: 0.005676872239
particles: 1204
bonds: 6739
slit_bonds: 4681
coordination_number: 3.418604651
broken_bonds: {tensile: 187, shear: 6}
steps: 18676
dt: 1.885444843e-07  # s
dt_critical: 2.094938715e-07  # s
wall_seconds: 4.316732508
setup_seconds: 0.625053453
particle_steps_per_second: 5209010.278
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 5.370746263, initial: 0, kinetic: 0.006723814793, bonds: 0.6771759414, contacts: 1.878778074, damping: 0.9758242399, friction: 1.591775336, broken_bonds: 0.2348391329, balance_error: -0.001048220132}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3940108307
  mean_overlap: 0.00617933747
  max_overlap: 0.0282075697
  residual_stress: 31532978.8  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.622382785
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.595162864  # 1/s
files:
  curve_csv: seed1007_brazilian_curve.csv
  curve_png: seed1007_brazilian_curve.png
  breaks_csv: seed1007_brazilian_breaks.csv
  breaks_png: seed1007_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:34:06Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
