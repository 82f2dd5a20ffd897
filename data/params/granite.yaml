# rockdem calibrate: micro-parameters fitted to data/targets/granite.yaml
rock: granite-representative
status: unreachable
material:
  k_n: 277652891.20058495 N/m
  k_T: 37567179.057355985 N/m
  R_n: 366.03300419784438 N
  R_T: 2928.2640335827541 N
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
  ucs_strain_rate: 0.4523954587955924 1/s
  brazilian_strain_rate: 0.9047909175911848 1/s
  approach_factor: 4
  control: ramp  # when the platen speed is set: docs/laboratory.md, "Loading control"
  elastic_rate: 0.0040000000000000001  # dimensionless rate of the elastic-only probes
  elastic_packing_strain: 0.00056745502394847799  # platen strain of the elastic packings' tests, 0.4 x the fit's sigma_c/E
time_step: {safety: 0.90000000000000002, estimate: spectral}
dimensionless:
  k_T/k_n: 0.13530267556341166
  R_T/R_n: 7.9999999999999982
  R_n/(k_n r): 0.00073825444951952657  # breaking stretch of the result
  E r/k_n: 0.32157314803976439
  sigma_c r^2/R_n: 0.61360855739763298
  sigma_t r^2/R_n: 0.10510262836505004  # means over the fitting packings
target: {E: 50000 MPa, nu: 0.25, sigma_c: 150 MPa, sigma_t: 10 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
strength_ratio_fixed: 8  # R_T/R_n held by the target file, not searched
achieved:
  E: {mean: 49787.294649544288 MPa, std: 1272.437780188646 MPa, n: 16, values: [51490.630277829885, 50443.644065581873, 49864.910735092817, 52145.690667451127, 48312.41032611188, 50347.310964187403, 47275.677841589444, 49366.382194885817, 49765.168186328534, 49563.578776118375, 48438.568106519378, 48931.104937428565, 51265.921018864756, 49259.178560259839, 49291.33984694301, 50835.197887515889]}
  nu: {mean: 0.24954390525780046, std: 0.0041556471722570812, n: 16, values: [0.25544120806148241, 0.25272261361662973, 0.24550759433657224, 0.24722046761733291, 0.24571890245714498, 0.24913883081860355, 0.25699828952339709, 0.24637304349440847, 0.25461443506170173, 0.24584108480530098, 0.24297469377184491, 0.24969954510895934, 0.2470796322958547, 0.24869169602490851, 0.25046752953030554, 0.25421291760036063]}
  sigma_c: {mean: 70.443754051353451 MPa, std: 1.4032002610707306 MPa, n: 3, values: [72.063654672707429, 69.664010616909337, 69.603596864443617]}
  sigma_t: {mean: 13.23571846951902 MPa, std: 0.29407033581152475 MPa, n: 3, values: [12.896741303656599, 13.422476191751704, 13.387937913148756]}
  elastic_packings: {seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016], E_factor: 0.99602204928523341, nu_offset: -0.00019938357200266488, full_E: [51709.679124659509, 49846.77044280171, 50242.735511043349], full_nu: [0.25301005718179148, 0.25356497955230511, 0.2470963792805877]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
errors: {E: -0.0042541070091142164, nu: -0.00045609474219954205, sigma_c: -0.53037497299097702, sigma_t: 0.323571846951902}  # verified means against targets; relative, nu absolute
noise:
  E: {scatter: 0.025095196310325096, std_error: 0.0088724917431192516, z: -0.47947150950163908, packings_needed: 13}
  nu: {scatter: 0.0065898728846976859, std_error: 0.0023298719019635449, z: -0.19575957880566708, packings_needed: 4}
  sigma_c: {scatter: 0.014891868781954764, std_error: 0.012159159944090404, z: -43.6193762915957, packings_needed: 2}
  sigma_t: {scatter: 0.038341287009002724, std_error: 0.031305529751219363, z: 10.335932645870615, packings_needed: 14}  # scatter per packing and the error's standard error, relative (nu absolute); z = error/std_error; packings_needed: fitting and verification packings each for two standard errors within the tolerance (docs/calibration.md, "Verification noise")
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 50000.000000000007 MPa, std: 1236.8292060011206 MPa, n: 16, values: [51490.641025035911, 51118.732295642279, 48213.216703179976, 50513.5691157123, 49816.377516558081, 50041.27239390344, 50679.187766269817, 49521.398965250453, 50933.764361429035, 51786.500951873117, 50925.176586201422, 48232.781510753455, 47416.647446003699, 49276.690178470715, 50175.955301834307, 49858.087881882151]}
    nu: {mean: 0.25197287557817993, std: 0.0083416692485772485, n: 16, values: [0.25294002088435302, 0.25096788366818618, 0.24626262634552612, 0.2486709728653213, 0.24332154264856165, 0.25535009780875823, 0.25177429713906019, 0.24430493105199627, 0.25987828658419032, 0.25369200588225732, 0.25292224781557698, 0.25289269911753243, 0.2466079061846253, 0.24576350693381158, 0.27844908242000482, 0.24776790190111822]}
    sigma_c: {mean: 70.434868477582654 MPa, std: 2.8302964578263139 MPa, n: 3, values: [69.964102553108262, 73.4710303711976, 67.869472508442087]}
    sigma_t: {mean: 12.064515261874512 MPa, std: 0.45555844355805913 MPa, n: 3, values: [12.039145245109003, 12.5322285849631, 11.622171955551437]}
    elastic_packings: {seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], E_factor: 1.0001218954360833, nu_offset: 0.0007009893460018235, full_E: [51340.513100183431, 51132.397344700315, 48349.679578974421], full_nu: [0.25333072442007609, 0.25133811092821023, 0.24550169554977899]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
verification:
  seeds: [1001, 1002, 1003]
unreachable:
  unmet:
    - "sigma_c: 70.43 MPa achievable against 150 MPa (-53.0 %, tolerance 3.0 %)"
    - "sigma_t: 12.06 MPa achievable against 10 MPa (+20.6 %, tolerance 3.0 %)"
    - "sigma_c/sigma_t: at most 5.86 with this contact model (at R_T/R_n = 8.00, from the fitted curves) against 15.00"
  closest_point: "the material above: the weighted least-squares compromise"
  model_option: "this target's sigma_c/sigma_t of 15.00 lies beyond the 5.86 that the bonded-sphere model reaches at this target's E and nu (at R_T/R_n = 8.00, from the fitted curves): the parameters above are the closest point, the least squares of the relative errors"
cost:
  elastic_probes: 47  # small-strain UCS, unbreakable bonds
  strength_probes: 9  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 12
  laboratory_tests: 71  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 71  # of those, simulated by this invocation
  read_from_journal: 0
  dem_seconds: 477.61011629699999  # DEM wall time of all those tests, summed; a test run alone uses every thread
  wall_seconds: 313.72736385399998  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: 839b447-dirty
  date: 2026-12-25T10:52:06Z
  target_file: data/targets/granite.yaml
  command: build/rockdem calibrate data/targets/granite.yaml -o data/params/granite.yaml --threads 2
  inputs:
    data/targets/granite.yaml: 40b4d511cdb92a2c
  input_hash: ea6841410e728340  # FNV-1a 64 of the input files and the command line
