test: ucs
config: <calibration>
E: 1.868751193e+10  # Pa, gauge strain
nu: 0.2123173269
sigma_c: 36604744.75  # Pa
E_platen: 1.784199082e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 13}
peak_force: 71873.24827  # N
peak_strain: 0.002434592452
particles: 4828
bonds: 16897
coordination_number: 6.99958575
broken_bonds: {tensile: 3521, shear: 91}
steps: 18712
dt: 3.281573457e-07  # s
dt_critical: 3.64619273e-07  # s
wall_seconds: 14.21170651
setup_seconds: 0.019667073
particle_steps_per_second: 6356839.406
neighbour_rebuilds: 29
stop_reason: post_peak
energy: {boundary_work: 11.00606699, initial: 0, kinetic: 0.02906736379, bonds: 4.647302056, contacts: 0.3903946425, damping: 4.223294272, friction: 0.6226558022, broken_bonds: 1.098820061, balance_error: 0.0004967448431}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3951547247
  mean_overlap: 0.0002961054734
  max_overlap: 0.001807906303
  residual_stress: 3536192.615  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.702894271  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3278945413  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:42Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
