test: ucs
config: <calibration>
E: 1.870732842e+10  # Pa, gauge strain
nu: 0.2337064548
sigma_c: 125947212.6  # Pa
E_platen: 1.604203459e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 48}
peak_force: 247296.7737  # N
peak_strain: 0.008412884708
particles: 4828
bonds: 28482
slit_bonds: 20026
coordination_number: 3.502899751
broken_bonds: {tensile: 2075, shear: 490}
steps: 88441
dt: 1.895140719e-07  # s
dt_critical: 2.10571191e-07  # s
wall_seconds: 81.31079889
setup_seconds: 0.012197881
particle_steps_per_second: 5251370.714
neighbour_rebuilds: 286
stop_reason: post_peak
energy: {boundary_work: 126.1798467, initial: 0, kinetic: 0.05801722919, bonds: 16.89823052, contacts: 53.54347771, damping: 11.4686585, friction: 38.95116262, broken_bonds: 5.152582426, balance_error: -0.0008536840392}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1010
  porosity: 0.3917783745
  mean_overlap: 0.000936692355
  max_overlap: 0.005880034513
  residual_stress: 4438761.797  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.3991715989  # 1/s
files:
  curve_csv: seed1010_ucs_curve.csv
  curve_png: seed1010_ucs_curve.png
  breaks_csv: seed1010_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 122d152
  date: 2026-12-21T19:36:01Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
