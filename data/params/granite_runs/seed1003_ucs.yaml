test: ucs
config: <calibration>
E: 5.024273551e+10  # Pa, gauge strain
nu: 0.2470963793
sigma_c: 69603596.86  # Pa
E_platen: 4.637983897e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 136666.3429  # N
peak_strain: 0.002313950881
particles: 4828
bonds: 17230
coordination_number: 7.137531069
broken_bonds: {tensile: 4241, shear: 0}
steps: 21997
dt: 1.962052775e-07  # s
dt_critical: 2.180058639e-07  # s
wall_seconds: 35.96062043
setup_seconds: 0.02701669
particle_steps_per_second: 2953272.628
neighbour_rebuilds: 7
stop_reason: post_peak
energy: {boundary_work: 21.92885127, initial: 0, kinetic: 0.03055480329, bonds: 9.855879009, contacts: 0.5069084349, damping: 9.061954575, friction: 0.2570936602, broken_bonds: 2.227337087, balance_error: 0.0004959811119}  # J; balance_error: (sum - work) / work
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
  residual_stress: 46567306.24  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.880685174  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4523954588  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:51:38Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
