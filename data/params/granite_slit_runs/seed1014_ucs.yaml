test: ucs
config: <calibration>
E: 4.936366136e+10  # Pa, gauge strain
nu: 0.256541528
sigma_c: 150789461  # Pa
E_platen: 4.219639143e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 26}
peak_force: 296074.4143  # N
peak_strain: 0.004079442237
particles: 4828
bonds: 28406
slit_bonds: 22755
coordination_number: 2.34092792
broken_bonds: {tensile: 1873, shear: 168}
steps: 62506
dt: 1.057908436e-07  # s
dt_critical: 1.175453818e-07  # s
wall_seconds: 119.4403216
setup_seconds: 2.600655196
particle_steps_per_second: 2526608.804
neighbour_rebuilds: 65
stop_reason: post_peak
energy: {boundary_work: 75.06937012, initial: 6.899206544e-28, kinetic: 0.05629683467, bonds: 6.375271707, contacts: 32.09312723, damping: 6.201061056, friction: 28.56612841, broken_bonds: 1.714592995, balance_error: -0.000837783565}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1014
  porosity: 0.3935729307
  mean_overlap: 0.0003611356978
  max_overlap: 0.001982961672
  residual_stress: 4339548.553  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.583088267
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1014_ucs_curve.csv
  curve_png: seed1014_ucs_curve.png
  breaks_csv: seed1014_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:29:55Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
