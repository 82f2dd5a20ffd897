test: ucs
config: <calibration>
E: 5.047896817e+10  # Pa, gauge strain
nu: 0.253074703
sigma_c: 66466463.78  # Pa
E_platen: 4.517794892e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 130506.5965  # N
peak_strain: 0.002124426377
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 3821, shear: 0}
steps: 72634
dt: 1.103022304e-07  # s
dt_critical: 1.225580338e-07  # s
wall_seconds: 78.34159953
setup_seconds: 0.014741314
particle_steps_per_second: 4476254.686
neighbour_rebuilds: 10
stop_reason: post_peak
energy: {boundary_work: 18.61237179, initial: 0, kinetic: 0.0114015178, bonds: 8.280675978, contacts: 0.4622834545, damping: 7.673311761, friction: 0.3037732773, broken_bonds: 1.885458433, balance_error: 0.000243527846}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 47374071.23  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.2214944412  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 9ea45d6
  date: 2026-12-15T02:21:16Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
