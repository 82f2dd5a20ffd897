test: brazilian
config: <calibration>
sigma_t: 12660176.92  # Pa, 2F/(pi D t)
first_breaks_radius: 0.4074032823  # mean rho/R of the first pre-peak breaks; uniform = 0.67
first_breaks_central_fraction: 0.7333333333  # share of those within R/2; uniform = 0.25
prepeak_breaks_central_fraction: 0.5298013245  # share within R/2; uniform = 0.25
peak_force: 24858.19925  # N
peak_strain: 0.009630879979
particles: 1204
bonds: 6738
slit_bonds: 4707
coordination_number: 3.373754153
broken_bonds: {tensile: 263, shear: 26}
steps: 29327
dt: 1.853023198e-07  # s
dt_critical: 2.058914665e-07  # s
wall_seconds: 7.718078976
setup_seconds: 0.004452733
particle_steps_per_second: 4574934.788
neighbour_rebuilds: 55
stop_reason: post_peak
energy: {boundary_work: 8.999367877, initial: 1.034189097e-29, kinetic: 0.005461116031, bonds: 0.8076315432, contacts: 2.785466199, damping: 1.685308855, friction: 3.27266758, broken_bonds: 0.4317815204, balance_error: -0.00122798216}  # J; balance_error: (sum - work) / work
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
  residual_stress: 33388521.74  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 1.563737826  # 1/s
files:
  curve_csv: seed1003_brazilian_curve.csv
  curve_png: seed1003_brazilian_curve.png
  breaks_csv: seed1003_brazilian_breaks.csv
  breaks_png: seed1003_brazilian_breaks.png
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:16:43Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
