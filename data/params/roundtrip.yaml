# rockdem calibrate: micro-parameters fitted to data/targets/roundtrip.yaml
rock: roundtrip
status: calibrated
material:
  k_n: 90698625.64997758 N/m
  k_T: 23275454.862820141 N/m
  R_n: 197.27290372369106 N
  R_T: 197.27290372369106 N
  friction: 0.5
  density: 2600 kg/m^3  # usable as the material: of a ucs, brazilian or cut config
specimen:
  radius: 0.001785714286 m
  radius_ratio: 1.5
  resolution: 14  # particles across the specimen diameter, D/(2r)
  bond_gap: 0.10000000000000001
  ucs: {shape: cylinder, diameter: 50.000000008000001 mm, height: 100.000000016 mm}
  brazilian: {shape: disc, diameter: 50.000000008000001 mm, height: 25.000000004 mm}
damping: {local: 0.69999999999999996, viscous: 0}
loading:
  dimensionless_rate: 0.0080000000000000002  # strain rate x H x sqrt(density r / k_n) x k_n r / R_n
  ucs_strain_rate: 0.43067775184267765 1/s
  brazilian_strain_rate: 0.86135550368535529 1/s
  approach_factor: 4
  elastic_rate: 0.0040000000000000001  # dimensionless rate of the elastic-only probes
time_step: {safety: 0.90000000000000002}
dimensionless:
  k_T/k_n: 0.2566241185687238
  R_T/R_n: 1
  R_n/(k_n r): 0.0012180209487840088  # breaking stretch of the result
  E r/k_n: 0.39028292887655391
  sigma_c r^2/R_n: 0.5694982963595
  sigma_t r^2/R_n: 0.10724411890025651  # means over the fitting packings
target: {E: 19822.950144529106 MPa, nu: 0.20655234480000001, sigma_c: 34.836643022627072 MPa, sigma_t: 6.7125613880683552 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 20108.049253830828 MPa, std: 330.6533950676743 MPa, n: 3, values: [20484.882820109466, 19972.82095782991, 19866.443983553108]}
  nu: {mean: 0.20452261684670137, std: 0.0026807973020059497, n: 3, values: [0.20485643040214269, 0.2070208743335421, 0.20169054580441931]}
  sigma_c: {mean: 35.385862288700594 MPa, std: 0.42156730895693934 MPa, n: 3, values: [35.314818159332958, 35.004330945841701, 35.838437760927135]}
  sigma_t: {mean: 6.8113297484671849 MPa, std: 0.42454177537028132 MPa, n: 3, values: [6.3990574024302571, 6.7877718781269731, 7.2471599648443217]}
errors: {E: 0.014382274445683629, nu: -0.0020297279532986434, sigma_c: 0.015765562305093406, sigma_t: 0.014713960094933531}  # verified means against targets; relative, nu absolute
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 19822.950144529106 MPa, std: 551.20801673873655 MPa, n: 3, values: [20157.591781377589, 20124.501919548511, 19186.756732661208]}
    nu: {mean: 0.20404813283334011, std: 0.0021802354656064926, n: 3, values: [0.20590575104969075, 0.20459084253483051, 0.20164780491549905]}
    sigma_c: {mean: 35.231888288489969 MPa, std: 1.2111048908981747 MPa, n: 3, values: [35.755657333557131, 36.092957258906821, 33.847050273005969]}
    sigma_t: {mean: 6.6346340996009276 MPa, std: 0.43901804567797381 MPa, n: 3, values: [6.5337379712750829, 6.2548475499802203, 7.1153167775474788]}
verification:
  seeds: [1001, 1002, 1003]
cost:
  elastic_probes: 15  # small-strain UCS, unbreakable bonds
  strength_probes: 15  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 18
  laboratory_tests: 51  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 51  # of those, simulated by this invocation
  read_from_journal: 0
  dem_seconds: 390.51971790700003  # DEM wall time of all those tests, summed; a test run alone uses every thread
  wall_seconds: 257.98697922500003  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: a650db6
  date: 2026-12-15T06:44:52Z
  target_file: data/targets/roundtrip.yaml
  command: build/rockdem calibrate data/targets/roundtrip.yaml -o data/params/roundtrip.yaml --threads 2
  inputs:
    data/targets/roundtrip.yaml: 627c8dd5741b2f37
  input_hash: 2d1c60b7ce5d5c93  # FNV-1a 64 of the input files and the command line
