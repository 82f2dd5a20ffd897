# rockdem calibrate: micro-parameters fitted to data/targets/granite.yaml
rock: granite-representative
status: unreachable
material:
  k_n: 277896378.681647 N/m
  k_T: 37612225.392190486 N/m
  R_n: 348.8799432057798 N
  R_T: 2791.0395456462379 N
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
  ucs_strain_rate: 0.43100633126860993 1/s
  brazilian_strain_rate: 0.86201266253721986 1/s
  approach_factor: 4
  control: ramp  # when the platen speed is set: docs/laboratory.md, "Loading control"
  elastic_rate: 0.0040000000000000001  # dimensionless rate of the elastic-only probes
  elastic_packing_strain: 0.00054158936672666811  # platen strain of the elastic packings' tests, 0.4 x the fit's sigma_c/E
time_step: {safety: 0.90000000000000002, estimate: spectral}
dimensionless:
  k_T/k_n: 0.13534622354787271
  R_T/R_n: 7.9999999999999982
  R_n/(k_n r): 0.00070304179249148157  # breaking stretch of the result
  E r/k_n: 0.32129139181046462
  sigma_c r^2/R_n: 0.60893136683079874
  sigma_t r^2/R_n: 0.1101280896334256  # means over the fitting packings
target: {E: 50000 MPa, nu: 0.25, sigma_c: 150 MPa, sigma_t: 10 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
strength_ratio_fixed: 8  # R_T/R_n held by the target file, not searched
achieved:
  E: {mean: 50213.138355844538 MPa, std: 1289.0790401068523 MPa, n: 16, values: [51969.790742445439, 50859.998820839108, 50277.283841772565, 52641.924536679639, 48724.81794927318, 50779.850759932022, 47675.647128413591, 49797.039118287226, 50188.084628865603, 49999.217582005775, 48866.272352199041, 49340.003226381101, 51672.891436700862, 49669.129161541176, 49704.593908965107, 51243.668499211199]}
  nu: {mean: 0.24927553369169012, std: 0.0042631150456819153, n: 16, values: [0.25590403076253948, 0.25258718506940753, 0.2451219426930458, 0.24620858308867477, 0.24550530172902796, 0.24891160803237458, 0.25677942769835521, 0.24631242418799612, 0.25434706664604212, 0.24552885495856733, 0.24272489946442008, 0.2495140930665152, 0.24647985049878829, 0.24851125242482255, 0.25028378917505417, 0.25368822957141079]}
  sigma_c: {mean: 67.354975745173363 MPa, std: 2.3160495459835766 MPa, n: 3, values: [69.994531693699699, 65.662848747277636, 66.407546794542725]}
  sigma_t: {mean: 13.097699913734745 MPa, std: 0.50915191102704271 MPa, n: 3, values: [12.912767560317132, 12.70685905863348, 13.673473122253615]}
  elastic_packings: {seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016], E_factor: 1.003444377632718, nu_offset: -0.00038372122699514843, full_E: [51706.171136113597, 50812.909781690105, 50587.99248725341], full_nu: [0.2531251126103653, 0.25329693035902751, 0.24719111555559978]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
errors: {E: 0.0042627671168906645, nu: -0.00072446630830988457, sigma_c: -0.55096682836551092, sigma_t: 0.30976999137347461}  # verified means against targets; relative, nu absolute
noise:
  E: {scatter: 0.025379677111611654, std_error: 0.0089730708949728056, z: 0.47506223530217451, packings_needed: 13}
  nu: {scatter: 0.0069404605482290089, std_error: 0.0024538233591052177, z: -0.29523979614166679, packings_needed: 4}
  sigma_c: {scatter: 0.017283828581710573, std_error: 0.014112186942307592, z: -39.041916792764518, packings_needed: 3}
  sigma_t: {scatter: 0.063263350835548585, std_error: 0.051654309655256622, z: 5.9969825062205766, packings_needed: 36}  # scatter per packing and the error's standard error, relative (nu absolute); z = error/std_error; packings_needed: fitting and verification packings each for two standard errors within the tolerance (docs/calibration.md, "Verification noise")
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 49999.999999999985 MPa, std: 1248.5652885634449 MPa, n: 16, values: [51487.658406863418, 51149.818319707694, 48216.167047292729, 50490.550719652929, 49826.753940560346, 50040.289816400851, 50701.749743165274, 49527.507506562441, 50949.001170895215, 51914.75226644631, 50906.437935691931, 48236.391968797143, 47421.927380167079, 49280.133057886807, 49969.416514573466, 49881.444205336156]}
    nu: {mean: 0.25211967887153336, std: 0.008841144459306562, n: 16, values: [0.25279783989742111, 0.2509914073283771, 0.24622960847770595, 0.24886063561638624, 0.24338630967067304, 0.25529468031918467, 0.25173846193834637, 0.24419581913808297, 0.2604110421658945, 0.25354689103984107, 0.25275733810925771, 0.25284341455730241, 0.24656845892375334, 0.24570069908695549, 0.28066515166426054, 0.24792710401109094]}
    sigma_c: {mean: 66.622419796039651 MPa, std: 2.8423225310364155 MPa, n: 3, values: [67.622437765375608, 68.829580997413018, 63.415240625330327]}
    sigma_t: {mean: 12.048976647531882 MPa, std: 0.73567291868455464 MPa, n: 3, values: [12.194593935327239, 12.700951659221989, 11.251384348046416]}
    elastic_packings: {seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16], E_factor: 0.99923526236086868, nu_offset: 0.00067030723137675996, full_E: [51729.607592863969, 51207.300598249916, 47916.735582749949], full_nu: [0.25311983017300238, 0.25109767438934116, 0.24580135114116045]}  # E and nu above: elastic-only tests on these packings, carried from the full tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; docs/calibration.md, "Elastic packings")
verification:
  seeds: [1001, 1002, 1003]
unreachable:
  unmet:
    - "sigma_c: 66.62 MPa achievable against 150 MPa (-55.6 %, tolerance 3.0 %)"
    - "sigma_t: 12.05 MPa achievable against 10 MPa (+20.5 %, tolerance 3.0 %)"
    - "sigma_c/sigma_t: at most 5.51 with this contact model (at R_T/R_n = 8.00, from the fitted curves) against 15.00"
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
  dem_seconds: 305.58000842599995  # DEM wall time of all those tests, summed; a test run alone uses every thread
  wall_seconds: 180.72994797600001  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: d03da20
  date: 2026-12-24T15:31:56Z
  target_file: data/targets/granite.yaml
  command: build/rockdem calibrate data/targets/granite.yaml -o data/params/granite.yaml --threads 2
  inputs:
    data/targets/granite.yaml: de41107131b17ac5
  input_hash: ece7af30416eca3d  # FNV-1a 64 of the input files and the command line
