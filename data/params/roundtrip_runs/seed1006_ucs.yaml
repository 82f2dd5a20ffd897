test: ucs
config: <calibration>
E: 1.967661618e+10  # Pa, gauge strain
nu: 0.2067754307
sigma_c: 33848850.47  # Pa
E_platen: 1.830603846e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 10}
peak_force: 66462.06251  # N
peak_strain: 0.002257162878
particles: 4828
bonds: 17160
coordination_number: 7.108533554
broken_bonds: {tensile: 3443, shear: 0}
steps: 19153
dt: 3.175787072e-07  # s
dt_critical: 3.528652302e-07  # s
wall_seconds: 10.84592276
setup_seconds: 0.012130063
particle_steps_per_second: 8525847.548
neighbour_rebuilds: 24
stop_reason: post_peak
energy: {boundary_work: 10.16953044, initial: 0, kinetic: 0.02189290393, bonds: 4.66191227, contacts: 0.312656356, damping: 4.060287112, friction: 0.1917667911, broken_bonds: 0.926803941, balance_error: 0.0005692427624}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1006
  porosity: 0.3896777258
  mean_overlap: 0.0009940607708
  max_overlap: 0.005086073735
  residual_stress: 12579153.49  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.835427887  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3154423646  # 1/s
files:
  curve_csv: seed1006_ucs_curve.csv
  curve_png: seed1006_ucs_curve.png
  breaks_csv: seed1006_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:51:16Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
