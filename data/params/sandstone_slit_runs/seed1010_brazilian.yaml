test: brazilian
config: <calibration>
sigma_t: 11270664.42  # Pa, 2F/(pi D t)
first_breaks_radius: 0.39903086  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.6  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.7111111111  # share within R/2; uniform = 0.25
peak_force: 22129.89783  # N
peak_strain: 0.006581277009
particles: 1204
bonds: 6752
slit_bonds: 4786
coordination_number: 3.265780731
broken_bonds: {tensile: 257, shear: 20}
steps: 32005
dt: 1.925896866e-07  # s
dt_critical: 2.139885407e-07  # s
wall_seconds: 9.600401437
setup_seconds: 0.797850746
particle_steps_per_second: 4013792.574
neighbour_rebuilds: 18
stop_reason: post_peak
energy: {boundary_work: 9.444537419, initial: 1.272848119e-29, kinetic: 0.01059061503, bonds: 0.8231721912, contacts: 2.793071556, damping: 1.747110531, friction: 3.669182372, broken_bonds: 0.3914439178, balance_error: -0.001055238067}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1010
  porosity: 0.3948043094
  mean_overlap: 0.006333241347
  max_overlap: 0.03118204954
  residual_stress: 32340843.92  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0.793355972
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1010_brazilian_curve.csv
  curve_png: seed1010_brazilian_curve.png
  breaks_csv: seed1010_brazilian_breaks.csv
  breaks_png: seed1010_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:23:21Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
