test: ucs
config: <calibration>
E: 1.872641851e+10  # Pa, gauge strain
nu: 0.2343166849
sigma_c: 131359703.7  # Pa
E_platen: 1.607096302e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 34}
peak_force: 257924.1751  # N
peak_strain: 0.009123973948
particles: 4828
bonds: 28520
slit_bonds: 20144
coordination_number: 3.469759735
broken_bonds: {tensile: 2320, shear: 720}
steps: 48223
dt: 1.845880336e-07  # s
dt_critical: 2.050978151e-07  # s
wall_seconds: 69.20919435
setup_seconds: 0.017786298
particle_steps_per_second: 3364013.209
neighbour_rebuilds: 383
stop_reason: post_peak
energy: {boundary_work: 147.2079158, initial: 0, kinetic: 0.0951154518, bonds: 15.90251434, contacts: 61.69240463, damping: 15.4790004, friction: 47.01229369, broken_bonds: 6.884787803, balance_error: -0.0009412848196}  # J; balance_error: (sum - work) / work
escaped_particles: 1  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1002
  porosity: 0.3894006318
  mean_overlap: 0.001173937464
  max_overlap: 0.00669470127
  residual_stress: 5810548.628  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1002_ucs_curve.csv
  curve_png: seed1002_ucs_curve.png
  breaks_csv: seed1002_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:26:38Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
