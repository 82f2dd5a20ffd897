test: ucs
config: <calibration>
E: 4.985303701e+10  # Pa, gauge strain
nu: 0.2561280619
sigma_c: 149514772.2  # Pa
E_platen: 4.270931755e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 26}
peak_force: 293571.5688  # N
peak_strain: 0.00418073332
particles: 4828
bonds: 28482
slit_bonds: 22844
coordination_number: 2.335542668
broken_bonds: {tensile: 2023, shear: 183}
steps: 62721
dt: 1.093689622e-07  # s
dt_critical: 1.215210691e-07  # s
wall_seconds: 132.4994164
setup_seconds: 2.194991331
particle_steps_per_second: 2285421.297
neighbour_rebuilds: 53
stop_reason: post_peak
energy: {boundary_work: 77.26720263, initial: 0, kinetic: 0.08635489598, bonds: 6.186659555, contacts: 30.28417236, damping: 6.959225746, friction: 31.80990983, broken_bonds: 1.865684506, balance_error: -0.0009731908594}  # J; balance_error: (sum - work) / work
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
  residual_stress: 11861347.4  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.177112146
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1010_ucs_curve.csv
  curve_png: seed1010_ucs_curve.png
  breaks_csv: seed1010_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:23:37Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
