test: ucs
config: <calibration>
E: 2.014049885e+10  # Pa, gauge strain
nu: 0.2078029182
sigma_c: 36764479.98  # Pa
E_platen: 1.808135015e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 9}
peak_force: 72186.88766  # N
peak_strain: 0.002515039721
particles: 4828
bonds: 17265
coordination_number: 7.152029826
broken_bonds: {tensile: 2838, shear: 98}
steps: 17095
dt: 3.264072998e-07  # s
dt_critical: 3.626747776e-07  # s
wall_seconds: 14.13496832
setup_seconds: 0.014420157
particle_steps_per_second: 5839041.033
neighbour_rebuilds: 8
stop_reason: post_peak
energy: {boundary_work: 10.50993739, initial: 1.027681364e-27, kinetic: 0.04122190556, bonds: 4.973395705, contacts: 0.5463525263, damping: 3.406182559, friction: 0.659696604, broken_bonds: 0.8860375637, balance_error: 0.000280637022}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1001
  porosity: 0.3875792517
  mean_overlap: 0.002107733774
  max_overlap: 0.01260227749
  residual_stress: 28389140.59  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.887895051  # neighbours per sphere within 0.1 x their mean radius, over the 1677 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3278945413  # 1/s
files:
  curve_csv: seed1001_ucs_curve.csv
  curve_png: seed1001_ucs_curve.png
  breaks_csv: seed1001_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:42:51Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
