# rockdem calibrate: micro-parameters fitted to data/targets/granite.yaml
rock: granite-representative
status: unreachable
material:
  k_n: 278930717.10437322 N/m
  k_T: 37752218.047954813 N/m
  R_n: 411.86750921780799 N
  R_T: 411.86751170479886 N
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
  ucs_strain_rate: 0.50787689079903464 1/s
  brazilian_strain_rate: 1.0157537815980693 1/s
  approach_factor: 4
  control: ramp  # when the platen speed is set: docs/laboratory.md, "Loading control"
  elastic_rate: 0.0040000000000000001  # dimensionless rate of the elastic-only probes
  elastic_packing_strain: 0.00053437629488201804  # platen strain of the elastic packings' tests, 0.4 x the fit's sigma_c/E
time_step: {safety: 0.90000000000000002, estimate: spectral}
dimensionless:
  k_T/k_n: 0.13534621944785052
  R_T/R_n: 1.0000000060383274
  R_n/(k_n r): 0.00082689281251038045  # breaking stretch of the result
  E r/k_n: 0.3200999703890785
  sigma_c r^2/R_n: 0.52452298013249488
  sigma_t r^2/R_n: 0.093328953391269592  # means over the fitting packings
target: {E: 50000 MPa, nu: 0.25, sigma_c: 150 MPa, sigma_t: 10 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 50258.927730904616 MPa, std: 1342.9301325386837 MPa, n: 16, values: [51955.947074838994, 50828.516158998937, 50280.43054546052, 53060.205806658843, 48758.642192303829, 50825.049211534388, 47692.691078840449, 49815.582743470506, 50198.672073301757, 50076.028208443146, 48827.790886175186, 49380.173553911882, 51839.67067202153, 49728.605537797121, 49749.89987805362, 51124.93807266323]}
  nu: {mean: 0.24854585024555359, std: 0.0044766182398570968, n: 16, values: [0.25582503230094777, 0.25197819059939403, 0.24439986196383834, 0.24322089535002805, 0.24483919692258327, 0.2482109364019415, 0.25613910922187977, 0.24552508344796692, 0.2536054330249487, 0.24479976886488744, 0.24208824137269985, 0.24879944648072969, 0.24657160442926215, 0.24780588995239969, 0.24961856344560351, 0.25330635014974673]}
  sigma_c: {mean: 67.962279183669352 MPa, std: 1.3586028236923979 MPa, n: 3, values: [68.671216885045965, 66.395846169228648, 68.819774496733487]}
  sigma_t: {mean: 13.267515982659118 MPa, std: 0.35323533631317483 MPa, n: 3, values: [12.859634975053494, 13.471581171048792, 13.471331801875072]}
  elastic_packings: {seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016], E_factor: 1.0010375832796023, nu_offset: -0.0010933149167138279, full_E: [51936.061257230336, 51013.339217018394, 50115.493305049713], full_nu: [0.25225758520066194, 0.25330125274020765, 0.24664424692331058]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
errors: {E: 0.0051785546180922459, nu: -0.0014541497544464099, sigma_c: -0.54691813877553763, sigma_t: 0.32675159826591194}  # verified means against targets; relative, nu absolute
noise:
  E: {scatter: 0.026190224464269864, std_error: 0.0092596426597415186, z: 0.5592607413034667, packings_needed: 14}
  nu: {scatter: 0.0065278539259562493, std_error: 0.0023079448888194457, z: -0.63006259876085391, packings_needed: 4}
  sigma_c: {scatter: 0.010826682904348199, std_error: 0.0088399495741889669, z: -61.868920652266887, packings_needed: 2}
  sigma_t: {scatter: 0.062487060182478932, std_error: 0.051020470991219098, z: 6.404323439549346, packings_needed: 35}  # scatter per packing and the error's standard error, relative (nu absolute); z = error/std_error; packings_needed: fitting and verification packings each for two standard errors within the tolerance (docs/calibration.md, "Verification noise")
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 50000 MPa, std: 1275.2168233535158 MPa, n: 16, values: [51437.578569038771, 51136.881056325779, 48187.333150356266, 50481.656648668424, 49779.300600048919, 50041.16818249417, 50581.783478009056, 49489.746965145372, 50948.632217894025, 52149.417246969024, 50901.218197087539, 48216.244588417685, 47403.310291285678, 49270.408919306901, 50184.218752463166, 49791.101136489255]}
    nu: {mean: 0.25153648382555205, std: 0.0080737626229549012, n: 16, values: [0.25256729287010526, 0.25062910712917918, 0.24611636731694717, 0.24884063742987661, 0.24337974275610999, 0.25515922688041559, 0.25175980196635339, 0.24403773157907915, 0.26007323899340618, 0.2493825343243149, 0.25288475888146089, 0.25271710278154746, 0.24644622911244976, 0.24558934204235275, 0.27700717292655885, 0.24799345421867491]}
    sigma_c: {mean: 67.748254044025273 MPa, std: 1.8517467941011245 MPa, n: 3, values: [68.679504561727171, 68.949525765921393, 65.615731804427227]}
    sigma_t: {mean: 12.054521695918002 MPa, std: 0.81003168779342649 MPa, n: 3, values: [12.720868153774406, 11.152896064579418, 12.289800869400178]}
    elastic_packings: {seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], E_factor: 0.99556446460341874, nu_offset: 0.00051589435117357918, full_E: [51720.532713951448, 50974.722139435442, 48066.537922333955], full_nu: [0.25298867545559894, 0.25050663750453184, 0.24581745435610089]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
verification:
  seeds: [1001, 1002, 1003]
unreachable:
  unmet:
    - "sigma_c: 67.75 MPa achievable against 150 MPa (-54.8 %, tolerance 3.0 %)"
    - "sigma_t: 12.05 MPa achievable against 10 MPa (+20.5 %, tolerance 3.0 %)"
    - "sigma_c/sigma_t: at most 5.62 with this contact model (at R_T/R_n = 1.00, from the fitted curves) against 15.00"
  closest_point: "the material above: the weighted least-squares compromise"
  model_option: "bonded spheres fail in local tension under compression, which caps sigma_c/sigma_t near 4-5 when every pair within the bonding gap is bonded; slit interfaces reach 10-14 (docs/calibration.md, \"Slit interfaces\"): in TARGET.yaml set bond_gap: 0.8, slit_fraction: 0.7, friction: 1 and rolling_friction: 1, as data/targets/sandstone_slit.yaml does (for the laboratory targets only: that rock cuts at 9-14x the plain model's force, set by the rolling resistance, docs/cutting.md, \"Stop 37\", and is far stronger confined than a typical sandstone, Hoek-Brown m about 44 against 17; a triaxial: target in TARGET.yaml checks that, docs/calibration.md, \"Triaxial target\")"
  strength_ratio_family: {from: 1, to: 7.9999999999999982}  # R_T/R_n [-] at which the strengths stay within a tolerance
  undetermined: "R_T/R_n is not fixed by these targets: from 1.00 to 8.00 the fitted curves give sigma_c and sigma_t within one tolerance of the closest point's (R_T/R_n = 1.00), so the packings' noise chose it; R_T, the bonds' shear strength, matters for cutting: set strength_ratio in TARGET.yaml to choose it"
cost:
  elastic_probes: 47  # small-strain UCS, unbreakable bonds
  strength_probes: 9  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 12
  laboratory_tests: 71  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 71  # of those, simulated by this invocation
  read_from_journal: 0
  dem_seconds: 206.90765334500006  # DEM wall time of all those tests, summed; a test run alone uses every thread
  wall_seconds: 115.66568027700001  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:38:28Z
  target_file: data/targets/granite.yaml
  command: build/rockdem calibrate data/targets/granite.yaml -o data/params/granite.yaml --threads 2
  inputs:
    data/targets/granite.yaml: df317237d08ba683
  input_hash: e2e37fbe32ba2943  # FNV-1a 64 of the input files and the command line
