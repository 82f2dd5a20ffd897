test: ucs
config: <calibration>
E: 1.879211711e+10  # Pa, gauge strain
nu: 0.2288986292
sigma_c: 126699961  # Pa
E_platen: 1.611623199e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 31}
peak_force: 248774.7918  # N
peak_strain: 0.009453080806
particles: 4828
bonds: 28582
slit_bonds: 20032
coordination_number: 3.541839271
broken_bonds: {tensile: 2430, shear: 698}
steps: 45901
dt: 1.8626597e-07  # s
dt_critical: 2.069621889e-07  # s
wall_seconds: 64.53563501
setup_seconds: 0.013444023
particle_steps_per_second: 3433917.215
neighbour_rebuilds: 169
stop_reason: post_peak
energy: {boundary_work: 145.0849043, initial: 7.168781992e-28, kinetic: 0.2074823021, bonds: 16.14584004, contacts: 57.57946713, damping: 16.92603249, friction: 47.24280026, broken_bonds: 6.858412452, balance_error: -0.0008606657099}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1016
  porosity: 0.3850486512
  mean_overlap: 0.003178879083
  max_overlap: 0.01757046528
  residual_stress: 16629867.52  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1016_ucs_curve.csv
  curve_png: seed1016_ucs_curve.png
  breaks_csv: seed1016_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:40:02Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
