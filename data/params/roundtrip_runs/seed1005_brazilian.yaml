test: brazilian
config: <calibration>
sigma_t: 5806769.708  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: false  # NOT a tensile strength: the failure started away from the centre (crushing under the flats or an off-centre crack)
first_breaks_radius: 0.8167239206  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.141025641  # share within R/2; uniform = 0.25
peak_force: 11873.10388  # N
peak_strain: 0.003946868148
particles: 1204
bonds: 4228
coordination_number: 7.023255814
broken_bonds: {tensile: 221, shear: 21}
steps: 12052
dt: 3.274604752e-07  # s
dt_critical: 3.638449725e-07  # s
wall_seconds: 2.257238
setup_seconds: 0.004680398
particle_steps_per_second: 6428479.407
neighbour_rebuilds: 4
stop_reason: post_peak
energy: {boundary_work: 1.117336313, initial: 0, kinetic: 0.003132406099, bonds: 0.329372524, contacts: 0.1920883818, damping: 0.373777208, friction: 0.1422985387, broken_bonds: 0.07771983107, balance_error: 0.0009420406371}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05000000001
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1005
  porosity: 0.3847885768
  mean_overlap: 0.01101227702
  max_overlap: 0.0524507525
  residual_stress: 157165775.5  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 8.19047619  # neighbours per sphere within 0.1 x their mean radius, over the 147 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.6557890826  # 1/s
files:
  curve_csv: seed1005_brazilian_curve.csv
  curve_png: seed1005_brazilian_curve.png
  breaks_csv: seed1005_brazilian_breaks.csv
  breaks_png: seed1005_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:43:28Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
