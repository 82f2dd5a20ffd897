test: ucs
config: <calibration>
E: 1.871651257e+10  # Pa, gauge strain
nu: 0.2117851026
sigma_c: 35796370.88  # Pa
E_platen: 1.785778135e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 14}
peak_force: 70286.00989  # N
peak_strain: 0.002394262561
particles: 4828
bonds: 16897
coordination_number: 6.99958575
broken_bonds: {tensile: 4431, shear: 0}
steps: 21897
dt: 3.278607372e-07  # s
dt_critical: 3.64289708e-07  # s
wall_seconds: 11.64331076
setup_seconds: 0.010329884
particle_steps_per_second: 9079781.36
neighbour_rebuilds: 37
stop_reason: post_peak
energy: {boundary_work: 12.45989568, initial: 0, kinetic: 0.02790816042, bonds: 5.396909225, contacts: 0.3496431168, damping: 5.251721753, friction: 0.2422099559, broken_bonds: 1.200267568, balance_error: 0.0007033846298}  # J; balance_error: (sum - work) / work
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
  residual_stress: 3531248.373  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.702894271  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3154423646  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:51:22Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
