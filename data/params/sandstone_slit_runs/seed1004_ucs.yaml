test: ucs
config: <calibration>
E: 1.911077758e+10  # Pa, gauge strain
nu: 0.2292323249
sigma_c: 130026014.3  # Pa
E_platen: 1.630160266e+10  # Pa, platen strain
fit: {stress_window: [0.1, 0.5], samples: 40}
peak_force: 255305.482  # N
peak_strain: 0.009358538865
particles: 4828
bonds: 28644
slit_bonds: 20112
coordination_number: 3.534382767
broken_bonds: {tensile: 2413, shear: 661}
steps: 49641
dt: 1.863721721e-07  # s
dt_critical: 2.070801913e-07  # s
wall_seconds: 74.17827045
setup_seconds: 0.012718031
particle_steps_per_second: 3230956.27
neighbour_rebuilds: 234
stop_reason: post_peak
energy: {boundary_work: 147.5617695, initial: 5.097800528e-29, kinetic: 0.1196782017, bonds: 17.04938692, contacts: 59.36967734, damping: 15.75062632, friction: 48.50249957, broken_bonds: 6.622570322, balance_error: -0.000998435138}  # J; balance_error: (sum - work) / work
escaped_particles: 0  # fragments frozen after leaving the domain
threads: 1
specimen:
  shape: cylinder
  diameter: 0.05
  width: 0
  height: 0.1
  mean_radius: 0.001785714286
  seed: 1004
  porosity: 0.3856780634
  mean_overlap: 0.002724906962
  max_overlap: 0.01517647575
  residual_stress: 13956016.29  # Pa, if the overlaps were unbonded; bonds are stress-free as made
  generation_seconds: 0
  from_cache: true
damping: {local: 0.7, viscous: 0}
strain_rate: 0.7889165712  # 1/s
files:
  curve_csv: seed1004_ucs_curve.csv
  curve_png: seed1004_ucs_curve.png
  breaks_csv: seed1004_ucs_breaks.csv
provenance:
  rockdem: 0.1.0
  commit: 17c58fe-dirty
  date: 2026-12-20T22:28:39Z
  command: ""
  inputs:
    {}
  input_hash: 14650fb0739d0383  # FNV-1a 64 of the input files and the command line
