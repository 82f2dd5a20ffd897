test: ucs
config: <calibration>
E: 5.021103273e+10  # Pa, gauge strain
nu: 0.2424074169
sigma_c: 147717770.8  # Pa
E_platen: 4.230986332e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 21}
peak_force: 290043.1648  # N
peak_strain: 0.003955443216
particles: 4828
bonds: 28404
slit_bonds: 22767
coordination_number: 2.335128418
broken_bonds: {tensile: 1834, shear: 172}
steps: 58567
dt: 1.079112083e-07  # s
dt_critical: 1.199013426e-07  # s
wall_seconds: 102.2905974
setup_seconds: 1.760105389
particle_steps_per_second: 2764295.87
neighbour_rebuilds: 111
stop_reason: post_peak
energy: {boundary_work: 72.87417401, initial: 1.226525608e-27, kinetic: 0.06652749617, bonds: 6.699155501, contacts: 30.88915983, damping: 5.842303476, friction: 27.6337862, broken_bonds: 1.682299076, balance_error: -0.0008362693426}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3951547247
  mean_overlap: 0.0002961054734
  max_overlap: 0.001807906303
  residual_stress: 3546311.904  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.746838212
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:19:54Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
