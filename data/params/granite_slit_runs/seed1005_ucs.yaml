test: ucs
config: <calibration>
E: 4.922479093e+10  # Pa, gauge strain
nu: 0.2499959562
sigma_c: 137530184.5  # Pa
E_platen: 4.16072467e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 23}
peak_force: 270039.8857  # N
peak_strain: 0.003681899488
particles: 4828
bonds: 28351
slit_bonds: 22724
coordination_number: 2.330985915
broken_bonds: {tensile: 1697, shear: 123}
steps: 59009
dt: 1.083149961e-07  # s
dt_critical: 1.203499957e-07  # s
wall_seconds: 89.32340212
setup_seconds: 1.989706164
particle_steps_per_second: 3189482.77
neighbour_rebuilds: 68
stop_reason: post_peak
energy: {boundary_work: 65.68393128, initial: 0, kinetic: 0.04548657049, bonds: 5.851875583, contacts: 27.72978264, damping: 5.580067583, friction: 25.01945566, broken_bonds: 1.40346842, balance_error: -0.0008189951856}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 4180065.682  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.976362651
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:16:46Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
