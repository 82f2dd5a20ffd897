test: ucs
config: <calibration>
E: 5.170617114e+10  # Pa, gauge strain
nu: 0.2531251126
sigma_c: 69994531.69  # Pa
E_platen: 4.55888096e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 13}
peak_force: 137433.9416  # N
peak_strain: 0.002437862007
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 4955, shear: 0}
steps: 26755
dt: 1.980022124e-07  # s
dt_critical: 2.200024583e-07  # s
wall_seconds: 14.05788777
setup_seconds: 0.010754882
particle_steps_per_second: 9188659.212
neighbour_rebuilds: 11
stop_reason: post_peak
energy: {boundary_work: 24.16958384, initial: 0, kinetic: 0.03784609999, bonds: 10.42081967, contacts: 0.5803167627, damping: 10.20583535, friction: 0.4118689893, broken_bonds: 2.524984287, balance_error: 0.000500104566}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3875792517
  mean_overlap: 0.002107733774
  max_overlap: 0.01260227749
  residual_stress: 87351940.15  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.887895051  # neighbours per sphere within 0.1 x their mean radius, over the 1677 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4310063313  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: d03da20
  date: 2026-12-24T15:31:32Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
