# rockdem calibrate: micro-parameters fitted to data/targets/granite.yaml
rock: granite-representative
status: unreachable
material:
  k_n: 277367080.10934561 N/m
  k_T: 37528508.557270184 N/m
  R_n: 352.62974318452206 N
  R_T: 2821.0379454761755 N
  friction: 0.5
  density: 2650 kg/m^3  # usable as the material: of a ucs, brazilian or cut config
specimen:
  radius: 0.0017857142857142859 m
  radius_ratio: 1.5
  resolution: 14  # particles across the specimen diameter, D/(2r)
  bond_gap: 0.10000000000000001
  elastic_packings: 16  # packings a side that E and nu are measured on
  ucs: {shape: cylinder, diameter: 50 mm, height: 100 mm}
  brazilian: {shape: disc, diameter: 50 mm, height: 25 mm}
damping: {local: 0.69999999999999996, viscous: 0}
loading:
  dimensionless_rate: 0.0080000000000000002  # strain rate x H x sqrt(density r / k_n) x k_n r / R_n
  ucs_strain_rate: 0.43605430056798972 1/s
  brazilian_strain_rate: 0.87210860113597943 1/s
  approach_factor: 4
  control: ramp  # when the platen speed is set: docs/laboratory.md, "Loading control"
  elastic_rate: 0.0040000000000000001  # dimensionless rate of the elastic-only probes
  elastic_packing_strain: 0.00055725391473629492  # platen strain of the elastic packings' tests, 0.4 x the fit's sigma_c/E
time_step: {safety: 0.90000000000000002, estimate: spectral}
dimensionless:
  k_T/k_n: 0.1353026773850575
  R_T/R_n: 7.9999999999999982
  R_n/(k_n r): 0.00071195419480020222  # breaking stretch of the result
  E r/k_n: 0.32190451098419992
  sigma_c r^2/R_n: 0.62198814438553485
  sigma_t r^2/R_n: 0.10904681547329215  # means over the fitting packings
target: {E: 50000 MPa, nu: 0.25, sigma_c: 150 MPa, sigma_t: 10 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
strength_ratio_fixed: 8  # R_T/R_n held by the target file, not searched
achieved:
  E: {mean: 49897.685862844606 MPa, std: 1266.401870132662 MPa, n: 16, values: [51623.254845366959, 50547.912583762722, 49977.891339618975, 52211.070323305779, 48418.905282959066, 50471.237378659527, 47382.31077594313, 49501.139425700087, 49875.691630769936, 49672.332639452099, 48568.203777793482, 49041.605711039592, 51350.571107528442, 49364.279652644334, 49405.82140653253, 50950.745924437018]}
  nu: {mean: 0.24939592922931406, std: 0.0041831074134927107, n: 16, values: [0.2555275324474866, 0.2526398205341997, 0.24532574539854354, 0.24690675370584222, 0.24558910407760257, 0.2490044671780916, 0.25687173670175245, 0.24630168255053558, 0.25448181318994245, 0.24568910803364497, 0.24280221660806045, 0.24958848991983187, 0.24679246094632909, 0.2485913837158821, 0.25035139150698155, 0.25387116115429798]}
  sigma_c: {mean: 67.520449760350829 MPa, std: 2.3822095990124197 MPa, n: 3, values: [70.249732362915566, 66.45276793463708, 65.858848983499826]}
  sigma_t: {mean: 13.071615410124824 MPa, std: 0.37628453381384375 MPa, n: 3, values: [12.742702456613317, 12.990201489828076, 13.481942283933078]}
  elastic_packings: {seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016], E_factor: 0.99928621748471136, nu_offset: -0.00031829358118190543, full_E: [51533.329701590483, 50036.430035832156, 50579.299031326038], full_nu: [0.25312183385233628, 0.25351604424219831, 0.2468552202856952]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
errors: {E: -0.0020462827431079189, nu: -0.00060407077068594384, sigma_c: -0.54986366826432787, sigma_t: 0.30716154101248239}  # verified means against targets; relative, nu absolute
noise:
  E: {scatter: 0.025034412870261955, std_error: 0.0088510015517930061, z: -0.23119222509834381, packings_needed: 13}
  nu: {scatter: 0.0067618727477379448, std_error: 0.0023906830367230072, z: -0.25267706400509066, packings_needed: 4}
  sigma_c: {scatter: 0.019821120622948295, std_error: 0.016183877218793323, z: -33.976015810711019, packings_needed: 4}
  sigma_t: {scatter: 0.054222341860729481, std_error: 0.044272356739179938, z: 6.9379984178852636, packings_needed: 27}  # scatter per packing and the error's standard error, relative (nu absolute); z = error/std_error; packings_needed: fitting and verification packings each for two standard errors within the tolerance (docs/calibration.md, "Verification noise")
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 50000.000000000015 MPa, std: 1236.8651673154125 MPa, n: 16, values: [51492.870793788323, 51143.740747952812, 48215.660096067964, 50497.129314188503, 49817.275790837455, 50043.443623851403, 50688.728343787989, 49515.373423041507, 50948.318934511961, 51794.110812962957, 50916.732430128381, 48236.737751611472, 47424.848731172751, 49285.52788681419, 50102.699478152543, 49876.801841129964]}
    nu: {mean: 0.2521889203318225, std: 0.0085992708109690636, n: 16, values: [0.25302541576966664, 0.25108411873916692, 0.24638406993962064, 0.24886522228814331, 0.24348034040109343, 0.25546763127250594, 0.25188415152551846, 0.24439693105914823, 0.2602194695779434, 0.25399748310667081, 0.25295698211511752, 0.25300344422885412, 0.24671461884956997, 0.24587075752234097, 0.27972533127557297, 0.24794675763822704]}
    sigma_c: {mean: 68.782364552358004 MPa, std: 3.464756044817451 MPa, n: 3, values: [68.087351586172076, 72.541945504556836, 65.717796566345086]}
    sigma_t: {mean: 12.058908007913033 MPa, std: 0.66814850219458077 MPa, n: 3, values: [12.306606360789099, 12.567835700103844, 11.302281962846155]}
    elastic_packings: {seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], E_factor: 1.0012193997076009, nu_offset: 0.0008102513864402805, full_E: [51636.623708217456, 51078.106875855803, 48137.541053735884], full_nu: [0.25325954125923733, 0.25163252597929758, 0.24560153720991942]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
verification:
  seeds: [1001, 1002, 1003]
unreachable:
  unmet:
    - "sigma_c: 68.78 MPa achievable against 150 MPa (-54.1 %, tolerance 3.0 %)"
    - "sigma_t: 12.06 MPa achievable against 10 MPa (+20.6 %, tolerance 3.0 %)"
    - "sigma_c/sigma_t: at most 5.67 with this contact model (at R_T/R_n = 8.00, from the fitted curves) against 15.00"
  closest_point: "the material above: the weighted least-squares compromise"
  model_option: "bonded spheres fail in local tension under compression, which caps sigma_c/sigma_t near 4-5 when every pair within the bonding gap is bonded; slit interfaces reach 10-14 (docs/calibration.md, \"Slit interfaces\"): in TARGET.yaml set bond_gap: 0.8, slit_fraction: 0.7, friction: 1 and rolling_friction: 1, as data/targets/sandstone_slit.yaml does (for the laboratory targets only: that rock cuts at 9-14x the plain model's force, set by the rolling resistance, docs/cutting.md, \"Stop 37\", and is far stronger confined than a typical sandstone, Hoek-Brown m about 44 against 17; a triaxial: target in TARGET.yaml checks that, docs/calibration.md, \"Triaxial target\")"
cost:
  elastic_probes: 47  # small-strain UCS, unbreakable bonds
  strength_probes: 9  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 12
  laboratory_tests: 71  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 71  # of those, simulated by this invocation
  read_from_journal: 0
  dem_seconds: 477.75462921099995  # DEM wall time of all those tests, summed; a test run alone uses every thread
  wall_seconds: 279.42136914899999  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: 32d60ef-dirty
  date: 2026-12-25T10:13:11Z
  target_file: data/targets/granite.yaml
  command: build/rockdem calibrate data/targets/granite.yaml -o data/params/granite.yaml --threads 2
  inputs:
    data/targets/granite.yaml: de41107131b17ac5
  input_hash: ece7af30416eca3d  # FNV-1a 64 of the input files and the command line
