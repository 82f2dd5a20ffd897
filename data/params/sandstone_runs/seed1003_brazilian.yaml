test: brazilian
config: <calibration>
sigma_t: 16840114.16  # Pa, k 2F/(pi D t), k = 0.960285 for the flats (Wang et al. 2004)
centre_split: true  # the failure started at the disc's centre
first_breaks_radius: 0.6092735887  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.2580645161  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.608974359  # share within R/2; uniform = 0.25
peak_force: 34432.9868  # N
peak_strain: 0.007790852859
particles: 1204
bonds: 4125
coordination_number: 6.852159468
broken_bonds: {tensile: 570, shear: 0}
steps: 11296
dt: 3.236607206e-07  # s
dt_critical: 3.596230229e-07  # s
wall_seconds: 1.478535195
setup_seconds: 0.016177525
particle_steps_per_second: 9198552.761
neighbour_rebuilds: 5
stop_reason: post_peak
energy: {boundary_work: 7.782936446, initial: 2.899617392e-29, kinetic: 0.02971991151, bonds: 3.293273375, contacts: 0.5397937362, damping: 2.897641926, friction: 0.09319919837, broken_bonds: 0.9381603954, balance_error: 0.001137372358}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: disc
  diameter: 0.05
  width: 0
  height: 0.025
  mean_radius: 0.001785714286
  seed: 1003
  porosity: 0.3926873787
  mean_overlap: 0.006492780453
  max_overlap: 0.03008694866
  residual_stress: 93613381.39  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.901408451  # neighbours per sphere within 0.1 x their mean radius, over the 142 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 1.651250677  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:46:12Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
