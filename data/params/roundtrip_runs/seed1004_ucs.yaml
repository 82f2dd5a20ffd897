test: ucs
config: <calibration>
E: 2.022939826e+10  # Pa, gauge strain
nu: 0.2067793092
sigma_c: 37640041.28  # Pa
E_platen: 1.756389758e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 29}
peak_force: 73906.04825  # N
peak_strain: 0.002821418758
particles: 4828
bonds: 17377
coordination_number: 7.198425849
broken_bonds: {tensile: 3221, shear: 112}
steps: 22849
dt: 3.224229416e-07  # s
dt_critical: 3.582477129e-07  # s
wall_seconds: 18.25530486
setup_seconds: 0.017077975
particle_steps_per_second: 6042899.466
neighbour_rebuilds: 24
stop_reason: post_peak
energy: {boundary_work: 11.14047067, initial: 0, kinetic: 0.03669447283, bonds: 4.730068071, contacts: 0.5405961743, damping: 4.076600498, friction: 0.745426855, broken_bonds: 1.013634029, balance_error: 0.0002288438082}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3856780634
  mean_overlap: 0.002724906962
  max_overlap: 0.01517647575
  residual_stress: 37202465.57  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.913895487  # neighbours per sphere within 0.1 x their mean radius, over the 1684 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3278945413  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:12Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
