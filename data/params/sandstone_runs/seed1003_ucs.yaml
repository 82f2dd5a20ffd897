test: ucs
config: <calibration>
E: 1.865609064e+10  # Pa, gauge strain
nu: 0.2271347359
sigma_c: 81467889.15  # Pa
E_platen: 1.763828603e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 19}
peak_force: 159961.8263  # N
peak_strain: 0.006242720115
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 3684, shear: 0}
steps: 18529
dt: 3.20644374e-07  # s
dt_critical: 3.562715266e-07  # s
wall_seconds: 10.59687381
setup_seconds: 0.017396526
particle_steps_per_second: 8441924.82
neighbour_rebuilds: 26
stop_reason: post_peak
energy: {boundary_work: 65.65190909, initial: 0, kinetic: 0.1512144752, bonds: 30.69798794, contacts: 1.97543398, damping: 26.20991405, friction: 0.693783498, broken_bonds: 5.96059238, balance_error: 0.00056384094}  # J; balance_error: (sum - work) / work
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
  residual_stress: 15910969.5  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.880685174  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.8307690931  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 2497382-dirty
  date: 2026-12-25T10:20:38Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
