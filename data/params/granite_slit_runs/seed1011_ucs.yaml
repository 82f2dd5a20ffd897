test: ucs
config: <calibration>
E: 5.069655679e+10  # Pa, gauge strain
nu: 0.2451499356
sigma_c: 145646162.5  # Pa
E_platen: 4.254576736e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 14}
peak_force: 285975.5713  # N
peak_strain: 0.003877777161
particles: 4828
bonds: 28420
slit_bonds: 22707
coordination_number: 2.366611433
broken_bonds: {tensile: 1812, shear: 154}
steps: 54413
dt: 1.097714237e-07  # s
dt_critical: 1.219682485e-07  # s
wall_seconds: 91.04641904
setup_seconds: 2.044263759
particle_steps_per_second: 2885406.881
neighbour_rebuilds: 119
stop_reason: post_peak
energy: {boundary_work: 71.54599619, initial: 3.06631402e-28, kinetic: 0.06301663126, bonds: 6.523344291, contacts: 29.00216579, damping: 6.415372106, friction: 27.8417005, broken_bonds: 1.641044486, balance_error: -0.0008295696604}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1011
  porosity: 0.3920293427
  mean_overlap: 0.0006483026244
  max_overlap: 0.00373171643
  residual_stress: 8366507.216  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.030418731
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1011_ucs_curve.csv
  curve_png: seed1011_ucs_curve.png
  breaks_csv: seed1011_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:24:46Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
