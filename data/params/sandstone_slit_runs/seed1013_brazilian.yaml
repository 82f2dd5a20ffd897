test: brazilian
config: <calibration>
sigma_t: 12057301.31  # Pa, 2F/(pi D t)
first_breaks_radius: 0.4712660636  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.8  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.8260869565  # share within R/2; uniform = 0.25
peak_force: 23674.45575  # N
peak_strain: 0.006726820762
particles: 1204
bonds: 6775
slit_bonds: 4757
coordination_number: 3.352159468
broken_bonds: {tensile: 260, shear: 15}
steps: 27471
dt: 1.970767062e-07  # s
dt_critical: 2.18974118e-07  # s
wall_seconds: 6.605350093
setup_seconds: 0.00362645
particle_steps_per_second: 5007317.331
neighbour_rebuilds: 12
stop_reason: post_peak
energy: {boundary_work: 8.653419576, initial: 5.097800528e-29, kinetic: 0.008794006661, bonds: 0.7295102169, contacts: 2.570141039, damping: 1.710035805, friction: 3.260798601, broken_bonds: 0.3626923054, balance_error: -0.001322899267}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1013
  porosity: 0.3857971624
  mean_overlap: 0.01025879479
  max_overlap: 0.05587399147
  residual_stress: 54545180.37  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.577833142  # 1/s
files:
  curve_csv: seed1013_brazilian_curve.csv
  curve_png: seed1013_brazilian_curve.png
  breaks_csv: seed1013_brazilian_breaks.csv
  breaks_png: seed1013_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:37:58Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
