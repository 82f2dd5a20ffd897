# rockdem calibrate: micro-parameters fitted to data/targets/sandstone.yaml
rock: sandstone-sandvik
status: unreachable
material:
  k_n: 94873910.500913933 N/m
  k_T: 17422844.266527396 N/m
  R_n: 379.27515171622264 N
  R_T: 3034.20119540828 N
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
  ucs_strain_rate: 0.82562533864421483 1/s
  brazilian_strain_rate: 1.6512506772884297 1/s
  approach_factor: 4
  control: ramp  # when the platen speed is set: docs/laboratory.md, "Loading control"
  elastic_rate: 0.0040000000000000001  # dimensionless rate of the elastic-only probes
  elastic_packing_strain: 0.0017700392789249545  # platen strain of the elastic packings' tests, 0.4 x the fit's sigma_c/E
time_step: {safety: 0.90000000000000002, estimate: spectral}
dimensionless:
  k_T/k_n: 0.1836421011270486
  R_T/R_n: 7.9999999516933782
  R_n/(k_n r): 0.0022386985404068342  # breaking stretch of the result
  E r/k_n: 0.35178269583057292
  sigma_c r^2/R_n: 0.67803518216500391
  sigma_t r^2/R_n: 0.12047335603344581  # means over the fitting packings
target: {E: 18690 MPa, nu: 0.23000000000000001, sigma_c: 127 MPa, sigma_t: 12 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 18622.146934408309 MPa, std: 433.34226497148654 MPa, n: 16, values: [19238.609134918159, 18842.488636154201, 18647.894542661194, 19369.309970005841, 18083.206997874779, 18799.912998103613, 17766.495786082865, 18532.531689681677, 18644.879955870696, 18556.690959812939, 18175.387382512021, 18323.773461570356, 19106.546673502842, 18422.579511413511, 18422.670621411686, 19021.372628956615]}
  nu: {mean: 0.22943189094103819, std: 0.0034178565509456155, n: 16, values: [0.23193221713706427, 0.23366915440047836, 0.22724136146767818, 0.22931921968083072, 0.22644514980566036, 0.22999976958220592, 0.23618002567960802, 0.22703804883040932, 0.23444476545457318, 0.22742002723990856, 0.22413418527857548, 0.2302206531707654, 0.22425201562073335, 0.22877961912475714, 0.23014776523150646, 0.22968627735185623]}
  sigma_c: {mean: 81.340664971122038 MPa, std: 2.3999829398704242 MPa, n: 3, values: [84.103965239178123, 79.777226957712557, 80.140802716475463]}
  sigma_t: {mean: 15.762659841974157 MPa, std: 1.0348682536137932 MPa, n: 3, values: [14.77641569796379, 15.671449672320882, 16.840114155637803]}
  elastic_packings: {seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016], E_factor: 0.99680748641609684, nu_offset: 0.00033676732113571695, full_E: [19207.002263039107, 18863.131534170472, 18658.858516523971], full_nu: [0.23230428569751441, 0.23340086863763013, 0.22713757867007611]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
errors: {E: -0.003630447597201214, nu: -0.00056810905896181874, sigma_c: -0.35952232306203113, sigma_t: 0.31355498683117977}  # verified means against targets; relative, nu absolute
noise:
  E: {scatter: 0.023814183291126303, std_error: 0.0084195852467873911, z: -0.431190788000687, packings_needed: 12}
  nu: {scatter: 0.0036516227582380533, std_error: 0.0012910436073426262, z: -0.44003862900585194, packings_needed: 2}
  sigma_c: {scatter: 0.017406973151917714, std_error: 0.014212734062841535, z: -25.295789077063212, packings_needed: 3}
  sigma_t: {scatter: 0.067032800652660721, std_error: 0.05473205254290732, z: 5.7289097021414941, packings_needed: 40}  # scatter per packing and the error's standard error, relative (nu absolute); z = error/std_error; packings_needed: fitting and verification packings each for two standard errors within the tolerance (docs/calibration.md, "Verification noise")
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 18690.000000000004 MPa, std: 456.52985567547734 MPa, n: 16, values: [19173.947045372974, 18989.923857287042, 18042.244169038026, 18845.879776744263, 18581.306415378127, 18672.735648883314, 18919.654388718121, 18518.07101271881, 19023.804468752918, 19390.156529288026, 19002.390436250746, 18042.536205136817, 17729.486215486017, 18409.387205374242, 19065.280778605411, 18633.195846965216]}
    nu: {mean: 0.22917253710298219, std: 0.0038712987658048709, n: 16, values: [0.23241591620780389, 0.23127196937422209, 0.22630117731473606, 0.22886617508132481, 0.22316175565061194, 0.23425011803836399, 0.22922677370527364, 0.22492446057206519, 0.23488422390117067, 0.22473189380757061, 0.23216988484945167, 0.2324278572582936, 0.22626871746584362, 0.22495714425383748, 0.2336279231501148, 0.22727460301703056]}
    sigma_c: {mean: 80.645970768920677 MPa, std: 2.0035826527982308 MPa, n: 3, values: [80.919276272403067, 82.498871113459813, 78.519764920899135]}
    sigma_t: {mean: 14.329183801472226 MPa, std: 0.4723831604789388 MPa, n: 3, values: [14.024350534402997, 14.873331669107463, 14.089869200906223]}
    elastic_packings: {seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], E_factor: 0.99954143061398815, nu_offset: 0.00025066158683376139, full_E: [19157.613670226612, 19010.495841143686, 18038.005560327743], full_nu: [0.23239512355767636, 0.2314774934620758, 0.22611644587700991]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
verification:
  seeds: [1001, 1002, 1003]
unreachable:
  unmet:
    - "sigma_c: 80.65 MPa achievable against 127 MPa (-36.5 %, tolerance 3.0 %)"
    - "sigma_t: 14.33 MPa achievable against 12 MPa (+19.4 %, tolerance 3.0 %)"
    - "sigma_c/sigma_t: at most 5.60 with this contact model (at R_T/R_n = 8.00, from the fitted curves) against 10.58"
  closest_point: "the material above: the weighted least-squares compromise"
  model_option: "this target's sigma_c/sigma_t of 10.58 lies beyond the 5.60 that the bonded-sphere model reaches at this target's E and nu (at R_T/R_n = 8.00, from the fitted curves): the parameters above are the closest point, the least squares of the relative errors"
  strength_ratio_family: {from: 1.4475908021945985, to: 7.9999999999999982}  # R_T/R_n [-] at which the strengths stay within a tolerance
  undetermined: "R_T/R_n is not fixed by these targets: from 1.45 to 8.00 the fitted curves give sigma_c and sigma_t within one tolerance of the closest point's (R_T/R_n = 8.00), so the packings' noise chose it; R_T, the bonds' shear strength, matters for cutting: set strength_ratio in TARGET.yaml to choose it"
cost:
  elastic_probes: 44  # small-strain UCS, unbreakable bonds
  strength_probes: 9  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 12
  laboratory_tests: 68  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 68  # of those, simulated by this invocation
  read_from_journal: 0
  dem_seconds: 206.94476716099996  # DEM wall time of all those tests, summed; a test run alone uses every thread
  wall_seconds: 119.733831361  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: d15073b-dirty
  date: 2026-12-25T11:46:26Z
  target_file: data/targets/sandstone.yaml
  command: build/rockdem calibrate data/targets/sandstone.yaml -o data/params/sandstone.yaml --threads 2
  inputs:
    data/targets/sandstone.yaml: 4ade85209351f9f6
  input_hash: 70b913436a481746  # FNV-1a 64 of the input files and the command line
