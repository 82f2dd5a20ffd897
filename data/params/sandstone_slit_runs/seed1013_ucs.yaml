test: ucs
config: <calibration>
E: 1.886860815e+10  # Pa, gauge strain
nu: 0.2307342328
sigma_c: 126507015.7  # Pa
E_platen: 1.615021964e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 32}
peak_force: 248395.9445  # N
peak_strain: 0.008683492183
particles: 4828
bonds: 28590
slit_bonds: 20048
coordination_number: 3.538525269
broken_bonds: {tensile: 1680, shear: 450}
steps: 82499
dt: 1.87158292e-07  # s
dt_critical: 2.079536578e-07  # s
wall_seconds: 74.05359596
setup_seconds: 0.011365485
particle_steps_per_second: 5378606.762
neighbour_rebuilds: 130
stop_reason: post_peak
energy: {boundary_work: 122.8615968, initial: 0, kinetic: 0.06135409369, bonds: 16.87738512, contacts: 52.79483762, damping: 12.54014214, friction: 35.98954462, broken_bonds: 4.496266541, balance_error: -0.0008307454786}  # J; balance_error: (sum - work) / work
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
  residual_stress: 12199562.91  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1013_ucs_curve.csv
  curve_png: seed1013_ucs_curve.png
  breaks_csv: seed1013_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:40:10Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
