# rockdem calibrate: micro-parameters fitted to data/targets/sandstone.yaml
rock: sandstone-sandvik
status: unreachable
material:
  k_n: 94867559.262155399 N/m
  k_T: 17421677.291386709 N/m
  R_n: 381.6253113818442 N
  R_T: 3053.0024726197798 N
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
  ucs_strain_rate: 0.83076909307138191 1/s
  brazilian_strain_rate: 1.6615381861427638 1/s
  approach_factor: 4
  control: ramp  # when the platen speed is set: docs/laboratory.md, "Loading control"
  elastic_rate: 0.0040000000000000001  # dimensionless rate of the elastic-only probes
  elastic_packing_strain: 0.0017846436813511791  # platen strain of the elastic packings' tests, 0.4 x the fit's sigma_c/E
time_step: {safety: 0.90000000000000002, estimate: spectral}
dimensionless:
  k_T/k_n: 0.18364209458835071
  R_T/R_n: 7.9999999516935238
  R_n/(k_n r): 0.0022527213310428876  # breaking stretch of the result
  E r/k_n: 0.35180624714684705
  sigma_c r^2/R_n: 0.68466615180573298
  sigma_t r^2/R_n: 0.1195250400553798  # means over the fitting packings
target: {E: 18690 MPa, nu: 0.23000000000000001, sigma_c: 127 MPa, sigma_t: 12 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 18615.481953059123 MPa, std: 433.64227713213666 MPa, n: 16, values: [19232.367202527181, 18836.454095884081, 18641.768234802559, 19363.326715456267, 18076.437143956933, 18792.809107720157, 17760.251713663711, 18525.626041273794, 18638.383616806186, 18549.61239286009, 18168.546399137147, 18314.374123406662, 19100.060906364444, 18416.070513432074, 18415.941457184214, 19015.681584470542]}
  nu: {mean: 0.22939224066464478, std: 0.0034169010040795682, n: 16, values: [0.23189475173777718, 0.23362029218768673, 0.22719803956373383, 0.22927545916914366, 0.22641114082860028, 0.22996782164833568, 0.23613658246219416, 0.22699813217306003, 0.23441057887148509, 0.22737245912286816, 0.22409871896859554, 0.23019224305145786, 0.22421517713690442, 0.22873569904375421, 0.23010058639004319, 0.2296481682786764]}
  sigma_c: {mean: 81.383414492872959 MPa, std: 1.606995439090295 MPa, n: 3, values: [82.946506530168648, 79.7358478027258, 81.467889145724428]}
  sigma_t: {mean: 15.693619770449445 MPa, std: 0.92745921631699912 MPa, n: 3, values: [14.824696520111649, 15.585946830498075, 16.670215960738609]}
  elastic_packings: {seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016], E_factor: 0.99652221486290382, nu_offset: 0.00029278485819955735, full_E: [19190.734023194309, 18863.764874830515, 18656.09063518899], full_nu: [0.23222149300185738, 0.23335685454886784, 0.22713473593847258]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
errors: {E: -0.00398705441096181, nu: -0.00060775933535522908, sigma_c: -0.35918571265454369, sigma_t: 0.30780164753745365}  # verified means against targets; relative, nu absolute
noise:
  E: {scatter: 0.023819474875554237, std_error: 0.0084214561044034988, z: -0.47344002765472082, packings_needed: 12}
  nu: {scatter: 0.0036517253977989168, std_error: 0.0012910798959073785, z: -0.47073720013902953, packings_needed: 2}
  sigma_c: {scatter: 0.014102106058004918, std_error: 0.011514321380241188, z: -31.194692313427495, packings_needed: 2}
  sigma_t: {scatter: 0.06382063673027788, std_error: 0.052109331682902341, z: 5.9068431238093737, packings_needed: 37}  # scatter per packing and the error's standard error, relative (nu absolute); z = error/std_error; packings_needed: fitting and verification packings each for two standard errors within the tolerance (docs/calibration.md, "Verification noise")
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 18689.999999999996 MPa, std: 456.43783664341925 MPa, n: 16, values: [19173.61735457449, 18989.796341886915, 18041.889859121871, 18844.719173684432, 18580.873589027673, 18672.48004226499, 18921.192535063641, 18519.642654656178, 19025.170611215395, 19388.031802426678, 19002.996443405871, 18042.479558302839, 17729.514587875819, 18409.051338456677, 19065.559122198076, 18632.984985838459]}
    nu: {mean: 0.22923173102298258, std: 0.0038723357667148845, n: 16, values: [0.23247311248893712, 0.23133097528818, 0.22635562819207741, 0.22892878058304114, 0.22321726728507074, 0.23430314361135743, 0.22928419401160413, 0.22497692020757543, 0.23494258148870723, 0.22480285377362746, 0.23223525253554278, 0.23248424903580586, 0.22632518924054137, 0.22501435293518152, 0.23370122186216136, 0.22733197382831052]}
    sigma_c: {mean: 81.939268706547949 MPa, std: 1.9577268990852563 MPa, n: 3, values: [80.944597338327185, 84.194633475552365, 80.678575305764298]}
    sigma_t: {mean: 14.30448160527375 MPa, std: 0.55934302515914947 MPa, n: 3, values: [13.803516324000878, 14.908008095897101, 14.201920395923272]}
    elastic_packings: {seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], E_factor: 0.99959568903031626, nu_offset: 0.00030920433777481549, full_E: [19156.354470172628, 19012.738433562925, 18036.210651847716], full_nu: [0.23240218934735701, 0.23163258940086145, 0.22612493722097612]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
verification:
  seeds: [1001, 1002, 1003]
unreachable:
  unmet:
    - "sigma_c: 81.94 MPa achievable against 127 MPa (-35.5 %, tolerance 3.0 %)"
    - "sigma_t: 14.3 MPa achievable against 12 MPa (+19.2 %, tolerance 3.0 %)"
    - "sigma_c/sigma_t: at most 5.66 with this contact model (at R_T/R_n = 8.00, from the fitted curves) against 10.58"
  closest_point: "the material above: the weighted least-squares compromise"
  model_option: "this target's sigma_c/sigma_t of 10.58 lies beyond the 5.66 that the bonded-sphere model reaches at this target's E and nu (at R_T/R_n = 8.00, from the fitted curves): the parameters above are the closest point, the least squares of the relative errors"
  strength_ratio_family: {from: 1.6158661440291453, to: 7.9999999999999982}  # R_T/R_n [-] at which the strengths stay within a tolerance
  undetermined: "R_T/R_n is not fixed by these targets: from 1.62 to 8.00 the fitted curves give sigma_c and sigma_t within one tolerance of the closest point's (R_T/R_n = 8.00), so the packings' noise chose it; R_T, the bonds' shear strength, matters for cutting: set strength_ratio in TARGET.yaml to choose it"
cost:
  elastic_probes: 44  # small-strain UCS, unbreakable bonds
  strength_probes: 9  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 12
  laboratory_tests: 68  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 68  # of those, simulated by this invocation
  read_from_journal: 0
  dem_seconds: 227.10839046999996  # DEM wall time of all those tests, summed; a test run alone uses every thread
  wall_seconds: 130.787829931  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: 2497382-dirty
  date: 2026-12-25T10:21:04Z
  target_file: data/targets/sandstone.yaml
  command: build/rockdem calibrate data/targets/sandstone.yaml -o data/params/sandstone.yaml --threads 2
  inputs:
    data/targets/sandstone.yaml: 4ade85209351f9f6
  input_hash: 70b913436a481746  # FNV-1a 64 of the input files and the command line
