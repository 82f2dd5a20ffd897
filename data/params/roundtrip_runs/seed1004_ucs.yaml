test: ucs
config: <calibration>
E: 2.0274865e+10  # Pa, gauge strain
nu: 0.2062797058
sigma_c: 37702418.72  # Pa
E_platen: 1.753495015e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 30}
peak_force: 74028.52607  # N
peak_strain: 0.002972649733
particles: 4828
bonds: 17377
coordination_number: 7.198425849
broken_bonds: {tensile: 4235, shear: 0}
steps: 25726
dt: 3.226485813e-07  # s
dt_critical: 3.584984236e-07  # s
wall_seconds: 16.63714165
setup_seconds: 0.010633958
particle_steps_per_second: 7465532.88
neighbour_rebuilds: 25
stop_reason: post_peak
energy: {boundary_work: 12.37785336, initial: 0, kinetic: 0.02725466988, bonds: 5.890882447, contacts: 0.4918153727, damping: 4.645954652, friction: 0.2253627943, broken_bonds: 1.103178282, balance_error: 0.0005327948215}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3856780634
  mean_overlap: 0.002724906962
  max_overlap: 0.01517647575
  residual_stress: 37150449.74  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.913895487  # neighbours per sphere within 0.1 x their mean radius, over the 1684 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3154423646  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:51:02Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
