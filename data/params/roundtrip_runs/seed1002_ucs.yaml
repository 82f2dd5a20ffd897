test: ucs
config: <calibration>
E: 1.958529025e+10  # Pa, gauge strain
nu: 0.2104713603
sigma_c: 34760571.37  # Pa
E_platen: 1.793019139e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 10}
peak_force: 68252.2223  # N
peak_strain: 0.002458251441
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 2900, shear: 73}
steps: 17613
dt: 3.234068913e-07  # s
dt_critical: 3.593409904e-07  # s
wall_seconds: 14.15979445
setup_seconds: 0.018223298
particle_steps_per_second: 6005423.617
neighbour_rebuilds: 14
stop_reason: post_peak
energy: {boundary_work: 9.941525426, initial: 1.664673946e-27, kinetic: 0.03083901818, bonds: 4.553972942, contacts: 0.434180187, damping: 3.542917321, friction: 0.5197585911, broken_bonds: 0.8640236912, balance_error: 0.00041908305}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 15489143.23  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.836026332  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3278945413  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:42:51Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
