test: ucs
config: <calibration>
E: 2.021437486e+10  # Pa, gauge strain
nu: 0.207750748
sigma_c: 36270098.22  # Pa
E_platen: 1.797159842e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 11}
peak_force: 71216.17134  # N
peak_strain: 0.002557493945
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 3898, shear: 0}
steps: 20091
dt: 3.272451121e-07  # s
dt_critical: 3.636056801e-07  # s
wall_seconds: 16.15870338
setup_seconds: 0.020151648
particle_steps_per_second: 6002916.554
neighbour_rebuilds: 15
stop_reason: post_peak
energy: {boundary_work: 11.76280032, initial: 1.026244479e-27, kinetic: 0.02115169575, bonds: 5.470304475, contacts: 0.4658193099, damping: 4.532769479, friction: 0.2625582585, broken_bonds: 1.015949076, balance_error: 0.0004889970103}  # J; balance_error: (sum - work) / work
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
  residual_stress: 28349447.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.887895051  # neighbours per sphere within 0.1 x their mean radius, over the 1677 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3154423646  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:50:41Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
