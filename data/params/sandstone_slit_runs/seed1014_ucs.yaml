test: ucs
config: <calibration>
E: 1.846417205e+10  # Pa, gauge strain
nu: 0.2338186617
sigma_c: 127706243.3  # Pa
E_platen: 1.586960166e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 40}
peak_force: 250750.6224  # N
peak_strain: 0.008900214614
particles: 4828
bonds: 28406
slit_bonds: 19894
coordination_number: 3.526097763
broken_bonds: {tensile: 2606, shear: 686}
steps: 51157
dt: 1.830331894e-07  # s
dt_critical: 2.033702104e-07  # s
wall_seconds: 79.77668986
setup_seconds: 1.980128656
particle_steps_per_second: 3095966.96
neighbour_rebuilds: 119
stop_reason: post_peak
energy: {boundary_work: 147.8810534, initial: 2.577517441e-28, kinetic: 0.1175603718, bonds: 16.88227438, contacts: 59.53160679, damping: 15.67029269, friction: 48.48950127, broken_bonds: 7.048702385, balance_error: -0.0009542502663}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1014
  porosity: 0.3935729307
  mean_overlap: 0.0003611356978
  max_overlap: 0.001982961672
  residual_stress: 1621238.907  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 1.96719775
  from_cache: false
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7818689128  # 1/s
files:
  curve_csv: seed1014_ucs_curve.csv
  curve_png: seed1014_ucs_curve.png
  breaks_csv: seed1014_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 674517f-dirty
  date: 2026-12-20T17:27:48Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
