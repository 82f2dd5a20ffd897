test: ucs
config: <calibration>
E: 1.873407674e+10  # Pa, gauge strain
nu: 0.2117729422
sigma_c: 34596868.64  # Pa
E_platen: 1.789921955e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 8}
peak_force: 67930.79275  # N
peak_strain: 0.002146048164
particles: 4828
bonds: 16897
coordination_number: 6.99958575
broken_bonds: {tensile: 1610, shear: 436}
steps: 13196
dt: 3.273785932e-07  # s
dt_critical: 3.637539924e-07  # s
wall_seconds: 6.81181049
setup_seconds: 0.01016116
particle_steps_per_second: 9352915.512
neighbour_rebuilds: 16
stop_reason: post_peak
energy: {boundary_work: 8.718446291, initial: 0, kinetic: 0.01349140456, bonds: 4.031313399, contacts: 0.5469002636, damping: 2.349154766, friction: 0.8817320924, broken_bonds: 0.8985541649, balance_error: 0.0003096652301}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1007
  porosity: 0.3951547247
  mean_overlap: 0.0002961054734
  max_overlap: 0.001807906303
  residual_stress: 3541657.264  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.702894271  # neighbours per sphere within 0.1 x their mean radius, over the 1693 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3693804491  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:55Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
