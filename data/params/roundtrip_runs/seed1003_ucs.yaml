test: ucs
config: <calibration>
E: 1.955954421e+10  # Pa, gauge strain
nu: 0.2041483741
sigma_c: 34130548.88  # Pa
E_platen: 1.820756288e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 9}
peak_force: 67015.17603  # N
peak_strain: 0.002396586474
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 3506, shear: 0}
steps: 18376
dt: 3.225921294e-07  # s
dt_critical: 3.584356994e-07  # s
wall_seconds: 12.17761327
setup_seconds: 0.013102188
particle_steps_per_second: 7285444.694
neighbour_rebuilds: 14
stop_reason: post_peak
energy: {boundary_work: 10.06316982, initial: 0, kinetic: 0.02074858624, bonds: 4.84024606, contacts: 0.3847167542, damping: 3.799318518, friction: 0.1659414953, broken_bonds: 0.8572766113, balance_error: 0.0005046328462}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.389613447
  mean_overlap: 0.001152372156
  max_overlap: 0.007282509054
  residual_stress: 15126339.58  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.880685174  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3154423646  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:50:56Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
