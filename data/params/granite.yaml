# rockdem calibrate: micro-parameters fitted to data/targets/granite.yaml
rock: granite-representative
status: unreachable
material:
  k_n: 276233210.20529813 N/m
  k_T: 37290039.207909308 N/m
  R_n: 357.50463902103473 N
  R_T: 2860.0371064116539 N
  friction: 0.5
  density: 2650 kg/m^3  # usable as the material: of a ucs, brazilian or cut config
specimen:
  radius: 0.0017857142857142859 m
  radius_ratio: 1.5
  resolution: 14  # particles across the specimen diameter, D/(2r)
  bond_gap: 0.10000000000000001
  ucs: {shape: cylinder, diameter: 50 mm, height: 100 mm}
  brazilian: {shape: disc, diameter: 50 mm, height: 25 mm}
damping: {local: 0.69999999999999996, viscous: 0}
loading:
  dimensionless_rate: 0.0040000000000000001  # strain rate x H x sqrt(density r / k_n) x k_n r / R_n
  ucs_strain_rate: 0.22149444116376787 1/s
  brazilian_strain_rate: 0.44298888232753575 1/s
  approach_factor: 4
time_step: {safety: 0.90000000000000002}
dimensionless:
  k_T/k_n: 0.13499477191824666
  R_T/R_n: 7.999999983897764
  R_n/(k_n r): 0.00072475933542888525  # breaking stretch of the result
  E r/k_n: 0.32322585043035423
  sigma_c r^2/R_n: 0.60645949873938165
  sigma_t r^2/R_n: 0.10753051638135791  # means over the fitting packings
target: {E: 50000 MPa, nu: 0.25, sigma_c: 150 MPa, sigma_t: 10 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 50572.407704416284 MPa, std: 771.29159404457914 MPa, n: 3, values: [51386.162354134372, 50478.968173370435, 49852.09258574406]}
  nu: {mean: 0.25100959746594287, std: 0.0038107961001929195, n: 3, values: [0.25334211102869658, 0.25307470297885049, 0.24661197839028162]}
  sigma_c: {mean: 68.691551999759142 MPa, std: 3.4914054625861879 MPa, n: 3, values: [72.71556462494182, 66.466463781660934, 66.892627592674657]}
  sigma_t: {mean: 13.43439771853266 MPa, std: 0.20428232014225772 MPa, n: 3, values: [13.473388998311066, 13.213429930695817, 13.616374226591095]}
errors: {E: 0.011448154088325557, nu: 0.0010095974659428686, sigma_c: -0.54205632000160575, sigma_t: 0.34343977185326602}  # verified means against targets; relative, nu absolute
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 50000.000000000007 MPa, std: 1786.6356620301581 MPa, n: 3, values: [51256.598149438709, 50788.665218041191, 47954.736632520122]}
    nu: {mean: 0.24997115586932822, std: 0.003860146660431964, n: 3, values: [0.25297446551927183, 0.25132183878732467, 0.24561716330138827]}
    sigma_c: {mean: 67.992269598126796 MPa, std: 2.0525472315498052 MPa, n: 3, values: [67.247996750180036, 70.313121902776402, 66.41569014142398]}
    sigma_t: {mean: 12.055617687619057 MPa, std: 0.31838132501055338 MPa, n: 3, values: [12.207526735508722, 12.26959315348628, 11.689733173862173]}
verification:
  seeds: [1001, 1002, 1003]
unreachable:
  unmet:
    - "sigma_c: 67.99 MPa achievable against 150 MPa (-54.7 %, tolerance 3.0 %)"
    - "sigma_t: 12.06 MPa achievable against 10 MPa (+20.6 %, tolerance 3.0 %)"
    - "sigma_c/sigma_t: at most 5.65 with this contact model (at R_T/R_n = 7.92, from the fitted curves) against 15.00"
  closest_point: "the material above: the weighted least-squares compromise"
  model_option: "bonded spheres fail in local tension under compression (every bond broken before the UCS peak breaks in tension), which caps sigma_c/sigma_t near 4-5 in this model; none of its opt-in options lifts that cap (docs/calibration.md: material.rolling_friction, material.bond_shear_friction and a wider specimen.bond_gap, up to coordination 11, all stay below 4.6), nor did kernel experiments (grains with stronger or unbreakable inner bonds, contacts stiffer in compression, flat-joint-like and partly slit interfaces, bonds left out: 3.1-5.4). What the literature uses to reach ~10 is grain interlocking: rigid clumps of overlapping spheres (Cho et al. 2007) or full flat joints with gapped elements (Potyondy 2012), not implemented in this version"
cost:
  elastic_probes: 15  # small-strain UCS, unbreakable bonds
  strength_probes: 9  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 12
  laboratory_tests: 39  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 39  # of those, simulated by this invocation
  read_from_journal: 0
  dem_seconds: 1078.0491222559999  # single-thread DEM time of all those tests
  wall_seconds: 683.15096974699998  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: 9ea45d6
  date: 2026-12-15T02:22:21Z
  target_file: data/targets/granite.yaml
  command: build/rockdem calibrate data/targets/granite.yaml -o /tmp/regen_g/granite.yaml --threads 2
  inputs:
    data/targets/granite.yaml: df317237d08ba683
  input_hash: e9cc26a42f7f4776  # FNV-1a 64 of the input files and the command line
