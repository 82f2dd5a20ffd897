test: ucs
config: <calibration>
E: 1.894681972e+10  # Pa, gauge strain
nu: 0.2037088266
sigma_c: 35112679.47  # Pa
E_platen: 1.78810899e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 9}
peak_force: 68943.58495  # N
peak_strain: 0.002361024529
particles: 4828
bonds: 16924
coordination_number: 7.010770505
broken_bonds: {tensile: 3855, shear: 0}
steps: 18866
dt: 3.221754478e-07  # s
dt_critical: 3.579727198e-07  # s
wall_seconds: 9.95453508
setup_seconds: 0.020034748
particle_steps_per_second: 9150105.682
neighbour_rebuilds: 11
stop_reason: post_peak
energy: {boundary_work: 10.59915652, initial: 0, kinetic: 0.02148818302, bonds: 4.665931127, contacts: 0.32253245, damping: 4.471449283, friction: 0.133820543, broken_bonds: 0.9903188144, balance_error: 0.0006023008198}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 4162310.18  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.714537964  # neighbours per sphere within 0.1 x their mean radius, over the 1699 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3154423646  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:51:08Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
