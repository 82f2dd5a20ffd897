test: ucs
config: <calibration>
E: 5.057672699e+10  # Pa, gauge strain
nu: 0.2429345273
sigma_c: 142627978.4  # Pa
E_platen: 4.293945049e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 15}
peak_force: 280049.3807  # N
peak_strain: 0.004025013741
particles: 4828
bonds: 28590
slit_bonds: 22937
coordination_number: 2.341756421
broken_bonds: {tensile: 1828, shear: 162}
steps: 58891
dt: 1.080094368e-07  # s
dt_critical: 1.200104853e-07  # s
wall_seconds: 113.6054005
setup_seconds: 2.244523912
particle_steps_per_second: 2502748.521
neighbour_rebuilds: 61
stop_reason: post_peak
energy: {boundary_work: 72.14413889, initial: 0, kinetic: 0.02918313314, bonds: 6.121759927, contacts: 29.36334247, damping: 6.59704937, friction: 28.30149728, broken_bonds: 1.671907233, balance_error: -0.0008233446068}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1013
  porosity: 0.3876508021
  mean_overlap: 0.002380484086
  max_overlap: 0.01529668285
  residual_stress: 32599914.22  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.230437113
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1013_ucs_curve.csv
  curve_png: seed1013_ucs_curve.png
  breaks_csv: seed1013_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:27:52Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
