test: ucs
config: <calibration>
E: 1.870307654e+10  # Pa, gauge strain
nu: 0.2328304191
sigma_c: 126931231.2  # Pa
E_platen: 1.603402498e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 49}
peak_force: 249228.8896  # N
peak_strain: 0.009008071846
particles: 4828
bonds: 28482
slit_bonds: 20026
coordination_number: 3.502899751
broken_bonds: {tensile: 2428, shear: 589}
steps: 49393
dt: 1.892238429e-07  # s
dt_critical: 2.102487143e-07  # s
wall_seconds: 94.6322288
setup_seconds: 2.007861013
particle_steps_per_second: 2519959.712
neighbour_rebuilds: 252
stop_reason: post_peak
energy: {boundary_work: 140.9537646, initial: 0, kinetic: 0.1447462714, bonds: 16.77385779, contacts: 56.28670407, damping: 15.2786407, friction: 46.16612469, broken_bonds: 6.162957663, balance_error: -0.0009984367679}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1010
  porosity: 0.3917783745
  mean_overlap: 0.000936692355
  max_overlap: 0.005880034513
  residual_stress: 4431354.474  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.995623678
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1010_ucs_curve.csv
  curve_png: seed1010_ucs_curve.png
  breaks_csv: seed1010_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:23:11Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
