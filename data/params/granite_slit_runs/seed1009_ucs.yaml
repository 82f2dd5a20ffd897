test: ucs
config: <calibration>
E: 4.946722462e+10  # Pa, gauge strain
nu: 0.2568554653
sigma_c: 144465544.8  # Pa
E_platen: 4.222702064e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 14}
peak_force: 283657.434  # N
peak_strain: 0.00378175333
particles: 4828
bonds: 28405
slit_bonds: 22734
coordination_number: 2.349212925
broken_bonds: {tensile: 1627, shear: 160}
steps: 56266
dt: 1.075539315e-07  # s
dt_critical: 1.195043683e-07  # s
wall_seconds: 86.45437163
setup_seconds: 2.100738357
particle_steps_per_second: 3142145.884
neighbour_rebuilds: 94
stop_reason: post_peak
energy: {boundary_work: 70.66221498, initial: 0, kinetic: 0.05778039931, bonds: 6.190406581, contacts: 29.70041849, damping: 6.19829963, friction: 26.93087999, broken_bonds: 1.529506482, balance_error: -0.0007772670116}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1009
  porosity: 0.3928897497
  mean_overlap: 0.0006579488004
  max_overlap: 0.003792527337
  residual_stress: 8501991.322  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 2.087828009
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.5098611119  # 1/s
files:
  curve_csv: seed1009_ucs_curve.csv
  curve_png: seed1009_ucs_curve.png
  breaks_csv: seed1009_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 5446ca2
  date: 2026-12-21T02:22:16Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
