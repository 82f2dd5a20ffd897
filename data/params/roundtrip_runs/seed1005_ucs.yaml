test: ucs
config: <calibration>
E: 1.896898261e+10  # Pa, gauge strain
nu: 0.2038040899
sigma_c: 33201515.84  # Pa
E_platen: 1.792144729e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 65191.02392  # N
peak_strain: 0.00198966051
particles: 4828
bonds: 16924
coordination_number: 7.010770505
broken_bonds: {tensile: 1043, shear: 614}
steps: 9640
dt: 3.214445085e-07  # s
dt_critical: 3.571605649e-07  # s
wall_seconds: 5.585224727
setup_seconds: 0.018669481
particle_steps_per_second: 8333043.391
neighbour_rebuilds: 6
stop_reason: post_peak
energy: {boundary_work: 7.756629765, initial: 0, kinetic: 0.02537959113, bonds: 3.096729517, contacts: 0.5341388304, damping: 2.229393305, friction: 1.239320454, broken_bonds: 0.6334368814, balance_error: 0.0002280389843}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3953063263
  mean_overlap: 0.0003294643691
  max_overlap: 0.001892232848
  residual_stress: 4167409.589  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.714537964  # neighbours per sphere within 0.1 x their mean radius, over the 1699 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.4110152773  # 1/s
files:
  curve_csv: seed1005_ucs_curve.csv
  curve_png: seed1005_ucs_curve.png
  breaks_csv: seed1005_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:17:02Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
