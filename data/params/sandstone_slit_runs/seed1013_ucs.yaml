test: ucs
config: <calibration>
E: 1.890782255e+10  # Pa, gauge strain
nu: 0.2295894912
sigma_c: 127261804.8  # Pa
E_platen: 1.61758217e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 33}
peak_force: 249877.9695  # N
peak_strain: 0.008755549648
particles: 4828
bonds: 28590
slit_bonds: 20048
coordination_number: 3.538525269
broken_bonds: {tensile: 2079, shear: 555}
steps: 47197
dt: 1.868716708e-07  # s
dt_critical: 2.076351898e-07  # s
wall_seconds: 69.01234311
setup_seconds: 2.874089343
particle_steps_per_second: 3301831.321
neighbour_rebuilds: 136
stop_reason: post_peak
energy: {boundary_work: 138.5102142, initial: 0, kinetic: 0.1281590308, bonds: 16.79286686, contacts: 56.06915388, damping: 16.39115109, friction: 43.524886, broken_bonds: 5.520158901, balance_error: -0.000605287173}  # J; balance_error: (sum - work) / work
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
  residual_stress: 12179204.51  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.858872492
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1013_ucs_curve.csv
  curve_png: seed1013_ucs_curve.png
  breaks_csv: seed1013_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:27:01Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
