# rockdem calibrate: micro-parameters fitted to data/targets/sandstone.yaml
rock: sandstone-sandvik
status: unreachable
material:
  k_n: 94562700.421149835 N/m
  k_T: 17354782.535967071 N/m
  R_n: 367.71282264419261 N
  R_T: 2941.7025633906032 N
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
  elastic_packing_strain: 0.0017
  dimensionless_rate: 0.0040000000000000001  # strain rate x H x sqrt(density r / k_n) x k_n r / R_n
  ucs_strain_rate: 0.40088598093932931 1/s
  brazilian_strain_rate: 0.80177196187865862 1/s
  approach_factor: 4
time_step: {safety: 0.90000000000000002, estimate: lanczos}  # not one of element, pair, spectral
dimensionless:
  k_T/k_n: 0.18352672310197171
  R_T/R_n: 7.9999999516934492
  R_n/(k_n r): 0.002177594122879893  # breaking stretch of the result
  E r/k_n: 0.35294042842853685
  sigma_c r^2/R_n: 0.67425892635002627
  sigma_t r^2/R_n: 0.12468259496171498  # means over the fitting packings
target: {E: 18690 MPa, nu: 0.23000000000000001, sigma_c: 127 MPa, sigma_t: 12 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 18926.551160307812 MPa, std: 318.53345572766614 MPa, n: 3, values: [19270.518774377702, 18867.387000369952, 18641.747706175785]}
  nu: {mean: 0.2307865168190843, std: 0.0033665655835309772, n: 3, values: [0.23212093461455904, 0.23328131056026988, 0.22695730528242403]}
  sigma_c: {mean: 78.800668964658882 MPa, std: 1.9293592763957124 MPa, n: 3, values: [80.792495606540356, 78.668987782054018, 76.940523505382288]}
  sigma_t: {mean: 16.239063029685777 MPa, std: 0.47350132080429969 MPa, n: 3, values: [16.303481705818747, 15.736650356425493, 16.677057026813092]}
errors: {E: 0.012656562884313161, nu: 0.0007865168190842875, sigma_c: -0.37952229161685913, sigma_t: 0.35325525247381462}  # verified means against targets; relative, nu absolute
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 18690.000000000004 MPa, std: 604.47475808883587 MPa, n: 3, values: [19123.361253024068, 18947.17404683162, 17999.464700144323]}
    nu: {mean: 0.23002632925008931, std: 0.0033808109647003783, n: 3, values: [0.23230420597305729, 0.23163299483041097, 0.22614178694679965]}
    sigma_c: {mean: 77.751993581179732 MPa, std: 2.2493364274433905 MPa, n: 3, values: [76.608870260907196, 80.343324082003136, 76.30378640062888]}
    sigma_t: {mean: 14.377741167812896 MPa, std: 0.24914763498352102 MPa, n: 3, values: [14.63708834976706, 14.355904599361507, 14.14023055431012]}
verification:
  seeds: [1001, 1002, 1003]
unreachable:
  unmet:
    - "sigma_c: 77.75 MPa achievable against 127 MPa (-38.8 %, tolerance 3.0 %)"
    - "sigma_t: 14.38 MPa achievable against 12 MPa (+19.8 %, tolerance 3.0 %)"
    - "sigma_c/sigma_t: at most 5.38 with this contact model (at R_T/R_n = 7.92, from the fitted curves) against 10.58"
  closest_point: "the material above: the weighted least-squares compromise"
  model_option: "bonded spheres fail in local tension under compression, which caps sigma_c/sigma_t near 4-5 in this model; none of its opt-in options lifts that cap (measured in docs/calibration.md: material.rolling_friction, material.bond_shear_friction, a wider specimen.bond_gap all stay below 5; nor did two experiments: grains of ~30 spheres with 10x or unbreakable inner bonds, 5.4, and 40-60 % of the bonds left out, 3.1-4.2). What is missing is what the literature adds for this: rigid clumps, polyhedral grains or flat-joint contacts, none implemented in this version"
cost:
  elastic_probes: 12  # small-strain UCS, unbreakable bonds
  strength_probes: 9  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 12
  laboratory_tests: 36  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 12  # of those, simulated by this invocation
  read_from_journal: 18
  dem_seconds: 814.34171214499986  # single-thread DEM time of all those tests
  wall_seconds: 246.47314185900001  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: 0778e30
  date: 2026-12-14T05:32:57Z
  target_file: data/targets/sandstone.yaml
  command: build/rockdem calibrate data/targets/sandstone.yaml -o data/params/sandstone.yaml --threads 2
