# rockdem calibrate: micro-parameters fitted to data/targets/sandstone.yaml
rock: sandstone-sandvik
status: unreachable
material:
  k_n: 94607867.384688929 N/m
  k_T: 17349406.770282641 N/m
  R_n: 368.77469570740487 N
  R_T: 2950.1975359688781 N
  friction: 0.5
  density: 2500 kg/m^3  # usable as the material: of a ucs, brazilian or cut config
specimen:
  radius: 0.0017857142857142859 m
  radius_ratio: 1.5
  resolution: 14  # particles across the specimen diameter, D/(2r)
  bond_gap: 0.10000000000000001
  ucs: {shape: cylinder, diameter: 50 mm, height: 100 mm}
  brazilian: {shape: disc, diameter: 50 mm, height: 25 mm}
damping: {local: 0.69999999999999996, viscous: 0}
loading:
  dimensionless_rate: 0.002  # strain rate x H x sqrt(density r / k_n) x k_n r / R_n
  ucs_strain_rate: 0.20097383448373779 1/s
  brazilian_strain_rate: 0.40194766896747558 1/s
  approach_factor: 4
time_step: {safety: 0.80000000000000004}
dimensionless:
  k_T/k_n: 0.18338228362909301
  R_T/R_n: 7.9999999194891585
  R_n/(k_n r): 0.002182839919183807  # breaking stretch of the result
  E r/k_n: 0.35277193031201676
  sigma_c r^2/R_n: 0.66959131271750039
  sigma_t r^2/R_n: 0.12436451099153563  # means over the fitting packings
target: {E: 18690 MPa, nu: 0.23000000000000001, sigma_c: 127 MPa, sigma_t: 12 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 18923.209146329456 MPa, std: 304.19931059329605 MPa, n: 3, values: [19251.966767469166, 18865.95661858673, 18651.70405293248]}
  nu: {mean: 0.23092125114971135, std: 0.0032213046381131716, n: 3, values: [0.23221405072331552, 0.2332953323706953, 0.22725437035512325]}
  sigma_c: {mean: 78.323960152809974 MPa, std: 1.7342143340955998 MPa, n: 3, values: [80.276231665939633, 76.961849901168762, 77.733798891321513]}
  sigma_t: {mean: 15.676906827020604 MPa, std: 0.32194266123871274 MPa, n: 3, values: [15.343028272121737, 15.702280183219731, 15.985412025720343]}
errors: {E: 0.012477749937370497, nu: 0.00092125114971133848, sigma_c: -0.38327590430858283, sigma_t: 0.30640890225171691}  # verified means against targets; relative, nu absolute
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 18690.000000000004 MPa, std: 607.80637898447776 MPa, n: 3, values: [19131.27215054887, 18942.003069524962, 17996.724779926171]}
    nu: {mean: 0.23006017786182203, std: 0.0033667395698247522, n: 3, values: [0.23233412055638264, 0.23165392506419391, 0.22619248796488953]}
    sigma_c: {mean: 77.436725102017149 MPa, std: 2.0335311659768567 MPa, n: 3, values: [77.400862841760102, 79.487950216476563, 75.421362247814798]}
    sigma_t: {mean: 14.382475201199897 MPa, std: 0.27008226972419808 MPa, n: 3, values: [14.660396624680574, 14.36604691046408, 14.120982068455035]}
verification:
  seeds: [1001, 1002, 1003]
unreachable:
  unmet:
    - "sigma_c: 77.44 MPa achievable against 127 MPa (-39.0 %, tolerance 3.0 %)"
    - "sigma_t: 14.38 MPa achievable against 12 MPa (+19.9 %, tolerance 3.0 %)"
    - "sigma_c/sigma_t: at most 5.37 with this contact model (at R_T/R_n = 7.95, from the fitted curves) against 10.58"
  closest_point: "the material above: the weighted least-squares compromise"
  model_option: "bonded spheres fail in local tension under compression, which caps sigma_c/sigma_t near 4-5 in this model; none of its opt-in options lifts that cap (measured in docs/calibration.md: material.rolling_friction, material.bond_shear_friction, a wider specimen.bond_gap all stay below 5). Grain interlocking is what is missing: clumped or non-spherical particles or flat-joint contacts, not implemented in this version"
cost:
  elastic_probes: 12  # small-strain UCS, unbreakable bonds
  strength_probes: 9  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 12
  laboratory_tests: 36  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 0  # of those, simulated by this invocation
  read_from_journal: 24
  dem_seconds: 1447.9271739920002  # single-thread DEM time of all those tests
  wall_seconds: 0.0067897060000000004  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: ec41607
  date: 2026-12-14T03:49:56Z
  target_file: data/targets/sandstone.yaml
  command: build/rockdem calibrate data/targets/sandstone.yaml -o data/params/sandstone.yaml --threads 2
