test: ucs
config: <calibration>
E: 2.018329686e+10  # Pa, gauge strain
nu: 0.2075682191
sigma_c: 33868393.85  # Pa
E_platen: 1.797545616e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 66500.43583  # N
peak_strain: 0.002144002634
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 952, shear: 667}
steps: 8737
dt: 3.272475186e-07  # s
dt_critical: 3.63608354e-07  # s
wall_seconds: 6.895078415
setup_seconds: 0.017955171
particle_steps_per_second: 6117731.15
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 7.686075665, initial: 1.027501771e-27, kinetic: 0.02299669585, bonds: 3.128492969, contacts: 0.6769275555, damping: 2.059998585, friction: 1.176135158, broken_bonds: 0.6237272228, balance_error: 0.000286559926}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3875792517
  mean_overlap: 0.002107733774
  max_overlap: 0.01260227749
  residual_stress: 28384179.41  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.887895051  # neighbours per sphere within 0.1 x their mean radius, over the 1677 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4110152773  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:16:45Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
