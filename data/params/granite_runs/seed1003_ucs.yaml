test: ucs
config: <calibration>
E: 5.057929903e+10  # Pa, gauge strain
nu: 0.2468552203
sigma_c: 65858848.98  # Pa
E_platen: 4.64533017e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 6}
peak_force: 129313.5476  # N
peak_strain: 0.002099007422
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 4134, shear: 0}
steps: 21757
dt: 1.963063407e-07  # s
dt_critical: 2.181181563e-07  # s
wall_seconds: 10.79120987
setup_seconds: 1.721981596
particle_steps_per_second: 9734107.413
neighbour_rebuilds: 9
stop_reason: post_peak
energy: {boundary_work: 19.85222593, initial: 0, kinetic: 0.02685366424, bonds: 9.072471804, contacts: 0.4580959542, damping: 7.993670303, friction: 0.3347722083, broken_bonds: 1.976576013, balance_error: 0.0005145023899}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.389613447
  mean_overlap: 0.001152372156
  max_overlap: 0.007282509054
  residual_stress: 46519370.66  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.71419802
  from_cache: false
  bulk_coordination: 7.880685174  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4360543006  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:12:15Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
