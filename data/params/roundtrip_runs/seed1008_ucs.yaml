test: ucs
config: <calibration>
E: 1.942734429e+10  # Pa, gauge strain
nu: 0.204604663
sigma_c: 34955381.14  # Pa
E_platen: 1.827852176e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 7}
peak_force: 68634.73039  # N
peak_strain: 0.002184261861
particles: 4828
bonds: 17213
coordination_number: 7.130488815
broken_bonds: {tensile: 1772, shear: 419}
steps: 12811
dt: 3.25042881e-07  # s
dt_critical: 3.611587567e-07  # s
wall_seconds: 6.543163962
setup_seconds: 0.01049513
particle_steps_per_second: 9452843.97
neighbour_rebuilds: 8
stop_reason: post_peak
energy: {boundary_work: 8.898966274, initial: 9.378261262e-28, kinetic: 0.01571062024, bonds: 4.016225011, contacts: 0.6078020106, damping: 2.537569374, friction: 0.8029773735, broken_bonds: 0.9216451171, balance_error: 0.0003329861009}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05000000001
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1008
  porosity: 0.3895395575
  mean_overlap: 0.001314415842
  max_overlap: 0.007156735527
  residual_stress: 17451748.68  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
  bulk_coordination: 7.829484902  # neighbours per sphere within 0.1 x their mean radius, over the 1689 spheres 5 mean radii or more from the walls
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3693804491  # 1/s
files:
  curve_csv: seed1008_ucs_curve.csv
  curve_png: seed1008_ucs_curve.png
  breaks_csv: seed1008_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:51:58Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
