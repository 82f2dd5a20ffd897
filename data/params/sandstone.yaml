# rockdem calibrate: micro-parameters fitted to data/targets/sandstone.yaml
rock: sandstone-sandvik
status: unreachable
material:
  k_n: 94814170.716287032 N/m
  k_T: 17412326.401342444 N/m
  R_n: 365.78514863933395 N
  R_T: 2926.281171444954 N
  friction: 0.5
  density: 2500 kg/m^3  # usable as the material: of a ucs, brazilian or cut config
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
  ucs_strain_rate: 0.79651042852832732 1/s
  brazilian_strain_rate: 1.5930208570566546 1/s
  approach_factor: 4
  control: ramp  # when the platen speed is set: docs/laboratory.md, "Loading control"
  elastic_rate: 0.0040000000000000001  # dimensionless rate of the elastic-only probes
  elastic_packing_strain: 0.0017305592124866201  # platen strain of the elastic packings' tests, 0.4 x the fit's sigma_c/E
time_step: {safety: 0.90000000000000002, estimate: spectral}
dimensionless:
  k_T/k_n: 0.18364687756902337
  R_T/R_n: 7.9999999516937264
  R_n/(k_n r): 0.0021604332104635492  # breaking stretch of the result
  E r/k_n: 0.35200434437029671
  sigma_c r^2/R_n: 0.67974875978342164
  sigma_t r^2/R_n: 0.12531002033556576  # means over the fitting packings
target: {E: 18690 MPa, nu: 0.23000000000000001, sigma_c: 127 MPa, sigma_t: 12 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 18604.296954666977 MPa, std: 432.32196965418507 MPa, n: 16, values: [19222.658072260267, 18825.59748980216, 18633.502577831936, 19350.719055367968, 18066.047550244813, 18781.710591057388, 17750.486605970262, 18516.648744291451, 18626.294166327498, 18538.556376550048, 18157.504854866096, 18306.43083264491, 19084.812909900986, 18405.540806581481, 18406.140324400149, 18996.100316574248]}
  nu: {mean: 0.22938442688105981, std: 0.0034222091511469993, n: 16, values: [0.23187144676803442, 0.23361723371155868, 0.22719871265043129, 0.22925307852126095, 0.22640732200307467, 0.22995485679438296, 0.2361364589337285, 0.22697631724281825, 0.23443012676964772, 0.22737483236222406, 0.22410836992015148, 0.23017936961050287, 0.22416578440789167, 0.22873715758035812, 0.23010220804036458, 0.22963755478052628]}
  sigma_c: {mean: 78.216211508125781 MPa, std: 2.0429029794430296 MPa, n: 3, values: [80.570662978007164, 77.164967082899125, 76.913004463471069]}
  sigma_t: {mean: 15.82068882465218 MPa, std: 1.2011853192480828 MPa, n: 3, values: [14.769211987837151, 15.563073225128971, 17.129781260990423]}
  elastic_packings: {seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016], E_factor: 0.99646744552463018, nu_offset: 0.00029391671732501012, full_E: [19194.331457913078, 18841.472522398712, 18645.954159582572], full_nu: [0.2322104720716455, 0.23344174533835388, 0.22703517572002496]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
errors: {E: -0.0045855026930456955, nu: -0.00061557311894019917, sigma_c: -0.38412431883365528, sigma_t: 0.31839073538768159}  # verified means against targets; relative, nu absolute
noise:
  E: {scatter: 0.023787753871833409, std_error: 0.0084102410359849777, z: -0.54522845105457285, packings_needed: 12}
  nu: {scatter: 0.0036522512488261932, std_error: 0.001291265812321019, z: -0.47672068219147024, packings_needed: 2}
  sigma_c: {scatter: 0.014553585001350365, std_error: 0.011882952393843607, z: -32.325663362302514, packings_needed: 2}
  sigma_t: {scatter: 0.075408125519797642, std_error: 0.061570476661083576, z: 5.1711591765039007, packings_needed: 51}  # scatter per packing and the error's standard error, relative (nu absolute); z = error/std_error; packings_needed: fitting and verification packings each for two standard errors within the tolerance (docs/calibration.md, "Verification noise")
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 18690 MPa, std: 456.53455402208431 MPa, n: 16, values: [19174.633736203716, 18990.293773880836, 18041.903672103355, 18848.367458363504, 18580.166139278179, 18672.425749322185, 18918.07417499775, 18517.511648294076, 19022.00943422499, 19387.583249846415, 19003.552331070099, 18042.458736588735, 17729.606160035459, 18409.278551751602, 19068.479042329982, 18633.656141709154]}
    nu: {mean: 0.22921898855696909, std: 0.003868638377376556, n: 16, values: [0.23246247112139734, 0.23130337807253346, 0.22636172470393112, 0.22888271945601707, 0.22321865945043357, 0.23430131684415165, 0.2292649967542166, 0.22497637748900831, 0.23492467408571782, 0.22477368744508977, 0.23222641733659494, 0.2324779828845879, 0.22631930604516642, 0.22501072941974742, 0.23367289360548238, 0.22732648219743018]}
    sigma_c: {mean: 77.974131555867558 MPa, std: 1.6306478298212581 MPa, n: 3, values: [78.013420451015236, 79.584779913877824, 76.3241943027096]}
    sigma_t: {mean: 14.374340328369286 MPa, std: 0.44139871138556042 MPa, n: 3, values: [14.140882390227128, 14.88344139857861, 14.098697196302115]}
    elastic_packings: {seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], E_factor: 1.0001263287584028, nu_offset: 0.00030210401201133386, full_E: [19178.439872032912, 19001.637834883462, 18026.75347527154], full_nu: [0.23234076816625779, 0.23167499914333115, 0.22611180658827285]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
verification:
  seeds: [1001, 1002, 1003]
unreachable:
  unmet:
    - "sigma_c: 77.97 MPa achievable against 127 MPa (-38.6 %, tolerance 3.0 %)"
    - "sigma_t: 14.37 MPa achievable against 12 MPa (+19.8 %, tolerance 3.0 %)"
    - "sigma_c/sigma_t: at most 5.42 with this contact model (at R_T/R_n = 8.00, from the fitted curves) against 10.58"
  closest_point: "the material above: the weighted least-squares compromise"
  model_option: "bonded spheres fail in local tension under compression, which caps sigma_c/sigma_t near 4-5 when every pair within the bonding gap is bonded; slit interfaces reach 10-14 (docs/calibration.md, \"Slit interfaces\"): in TARGET.yaml set bond_gap: 0.8, slit_fraction: 0.7, friction: 1 and rolling_friction: 1, as data/targets/sandstone_slit.yaml does (for the laboratory targets only: that rock cuts at 9-14x the plain model's force, set by the rolling resistance, docs/cutting.md, \"Stop 37\", and is far stronger confined than a typical sandstone, Hoek-Brown m about 44 against 17; a triaxial: target in TARGET.yaml checks that, docs/calibration.md, \"Triaxial target\")"
  strength_ratio_family: {from: 1.4048193437306202, to: 7.9999999999999982}  # R_T/R_n [-] at which the strengths stay within a tolerance
  undetermined: "R_T/R_n is not fixed by these targets: from 1.40 to 8.00 the fitted curves give sigma_c and sigma_t within one tolerance of the closest point's (R_T/R_n = 8.00), so the packings' noise chose it; R_T, the bonds' shear strength, matters for cutting: set strength_ratio in TARGET.yaml to choose it"
cost:
  elastic_probes: 44  # small-strain UCS, unbreakable bonds
  strength_probes: 9  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 12
  laboratory_tests: 68  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 68  # of those, simulated by this invocation
  read_from_journal: 0
  dem_seconds: 267.66110997800001  # DEM wall time of all those tests, summed; a test run alone uses every thread
  wall_seconds: 149.96271410099999  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: f5bc20a
  date: 2026-12-24T14:36:32Z
  target_file: data/targets/sandstone.yaml
  command: build/rockdem calibrate data/targets/sandstone.yaml -o data/params/sandstone.yaml --threads 2
  inputs:
    data/targets/sandstone.yaml: 4ade85209351f9f6
  input_hash: 70b913436a481746  # FNV-1a 64 of the input files and the command line
