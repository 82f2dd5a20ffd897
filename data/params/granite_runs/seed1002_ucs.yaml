test: ucs
config: <calibration>
E: 4.984677044e+10  # Pa, gauge strain
nu: 0.2535649796
sigma_c: 69664010.62  # Pa
E_platen: 4.534979719e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 9}
peak_force: 136784.965  # N
peak_strain: 0.002226026153
particles: 4828
bonds: 17122
coordination_number: 7.092792046
broken_bonds: {tensile: 4259, shear: 0}
steps: 22843
dt: 1.976497369e-07  # s
dt_critical: 2.196108187e-07  # s
wall_seconds: 17.92135622
setup_seconds: 0.021516635
particle_steps_per_second: 6153887.165
neighbour_rebuilds: 15
stop_reason: post_peak
energy: {boundary_work: 22.33195958, initial: 0, kinetic: 0.02979701318, bonds: 9.635654839, contacts: 0.5345976596, damping: 9.465193857, friction: 0.4094915142, broken_bonds: 2.266966538, balance_error: 0.0004362287412}  # J; balance_error: (sum - work) / work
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
  residual_stress: 47617546.91  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.836026332  # neighbours per sphere within 0.1 x their mean radius, over the 1671 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4523954588  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:50:57Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
