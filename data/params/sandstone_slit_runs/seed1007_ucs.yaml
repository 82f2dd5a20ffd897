test: ucs
config: <calibration>
E: 1.872458605e+10  # Pa, gauge strain
nu: 0.2286256705
sigma_c: 125562740.4  # Pa
E_platen: 1.591705412e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 33}
peak_force: 246541.8642  # N
peak_strain: 0.008875034003
particles: 4828
bonds: 28404
slit_bonds: 19936
coordination_number: 3.507870754
broken_bonds: {tensile: 2115, shear: 557}
steps: 87843
dt: 1.869880821e-07  # s
dt_critical: 2.077645357e-07  # s
wall_seconds: 78.65770246
setup_seconds: 0.012788558
particle_steps_per_second: 5391792.421
neighbour_rebuilds: 201
stop_reason: post_peak
energy: {boundary_work: 132.6950298, initial: 4.589912788e-28, kinetic: 0.04784335788, bonds: 16.00144268, contacts: 53.59552179, damping: 13.51385384, friction: 43.77875424, broken_bonds: 5.638929962, balance_error: -0.0008944111344}  # J; balance_error: (sum - work) / work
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
  residual_stress: 1327103.344  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1007_ucs_curve.csv
  curve_png: seed1007_ucs_curve.png
  breaks_csv: seed1007_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:33:29Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
