test: ucs
config: <calibration>
E: 1.879585966e+10  # Pa, gauge strain
nu: 0.2322098972
sigma_c: 128534497.7  # Pa
E_platen: 1.620178707e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 37}
peak_force: 252376.896  # N
peak_strain: 0.009024386874
particles: 4828
bonds: 28523
slit_bonds: 20046
coordination_number: 3.511599006
broken_bonds: {tensile: 2499, shear: 697}
steps: 50689
dt: 1.845616412e-07  # s
dt_critical: 2.050684903e-07  # s
wall_seconds: 81.94001963
setup_seconds: 0.023023665
particle_steps_per_second: 2986654.056
neighbour_rebuilds: 196
stop_reason: post_peak
energy: {boundary_work: 145.5320775, initial: 0, kinetic: 0.09295359653, bonds: 16.74968033, contacts: 59.48170387, damping: 16.16870219, friction: 45.92533322, broken_bonds: 6.98188876, balance_error: -0.0009057493261}  # J; balance_error: (sum - work) / work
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
  residual_stress: 10636426.13  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:14:32Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
