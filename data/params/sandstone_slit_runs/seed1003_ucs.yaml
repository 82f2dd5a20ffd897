test: ucs
config: <calibration>
E: 1.886655583e+10  # Pa, gauge strain
nu: 0.2287888205
sigma_c: 135092537  # Pa
E_platen: 1.610237002e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 39}
peak_force: 265253.5761  # N
peak_strain: 0.009756145397
particles: 4828
bonds: 28506
slit_bonds: 19860
coordination_number: 3.581607291
broken_bonds: {tensile: 2749, shear: 901}
steps: 51745
dt: 1.867000523e-07  # s
dt_critical: 2.074445026e-07  # s
wall_seconds: 70.49827749
setup_seconds: 2.014472232
particle_steps_per_second: 3543701.618
neighbour_rebuilds: 157
stop_reason: post_peak
energy: {boundary_work: 165.2440323, initial: 0, kinetic: 0.1265707126, bonds: 16.68164463, contacts: 66.97961093, damping: 17.7125583, friction: 55.27425197, broken_bonds: 8.311085784, balance_error: -0.0009580372045}  # J; balance_error: (sum - work) / work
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
  residual_stress: 5663568.223  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.006110582
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7975814321  # 1/s
files:
  curve_csv: seed1003_ucs_curve.csv
  curve_png: seed1003_ucs_curve.png
  breaks_csv: seed1003_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 0c8be11-dirty
  date: 2026-12-19T04:30:29Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
