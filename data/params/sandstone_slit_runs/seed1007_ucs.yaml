test: ucs
config: <calibration>
E: 1.876341473e+10  # Pa, gauge strain
nu: 0.2275201554
sigma_c: 125912747.6  # Pa
E_platen: 1.593287535e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 34}
peak_force: 247229.1018  # N
peak_strain: 0.00887236109
particles: 4828
bonds: 28404
slit_bonds: 19936
coordination_number: 3.507870754
broken_bonds: {tensile: 2302, shear: 634}
steps: 48052
dt: 1.875647649e-07  # s
dt_critical: 2.084052944e-07  # s
wall_seconds: 69.33860649
setup_seconds: 1.351397173
particle_steps_per_second: 3345828.071
neighbour_rebuilds: 154
stop_reason: post_peak
energy: {boundary_work: 141.6222391, initial: 4.582253228e-28, kinetic: 0.09430793464, bonds: 16.04357834, contacts: 56.31581329, damping: 15.11344799, friction: 47.65125785, broken_bonds: 6.272381527, balance_error: -0.0009281889922}  # J; balance_error: (sum - work) / work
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
  residual_stress: 1324888.699  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.339565902
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:20:39Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
