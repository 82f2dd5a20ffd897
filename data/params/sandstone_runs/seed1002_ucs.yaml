test: ucs
config: <calibration>
E: 1.886376487e+10  # Pa, gauge strain
nu: 0.2333568545
sigma_c: 79735847.8  # Pa
E_platen: 1.745356552e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 24}
peak_force: 156560.9711  # N
peak_strain: 0.006131888158
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 3739, shear: 0}
steps: 19681
dt: 3.211011383e-07  # s
dt_critical: 3.567790426e-07  # s
wall_seconds: 10.3617116
setup_seconds: 0.010193236
particle_steps_per_second: 9170286.888
neighbour_rebuilds: 29
stop_reason: post_peak
energy: {boundary_work: 66.6199694, initial: 0, kinetic: 0.09740535343, bonds: 30.99037493, contacts: 1.959167689, damping: 26.4373567, friction: 0.9778706876, broken_bonds: 6.194026512, balance_error: 0.0005438680004}  # J; balance_error: (sum - work) / work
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
  residual_stress: 16269812.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.836026332  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8307690931  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 2497382-dirty
  date: 2026-12-25T10:20:25Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
