# rockdem calibrate: micro-parameters fitted to data/targets/roundtrip.yaml
rock: roundtrip
status: calibrated
material:
  k_n: 91341261.754481331 N/m
  k_T: 22704063.727413766 N/m
  R_n: 196.52420018331682 N
  R_T: 196.52420057887409 N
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
  dimensionless_rate: 0.0040000000000000001  # strain rate x H x sqrt(density r / k_n) x k_n r / R_n
  ucs_strain_rate: 0.21376563630695486 1/s
  brazilian_strain_rate: 0.42753127261390972 1/s
  approach_factor: 4
time_step: {safety: 0.90000000000000002}
dimensionless:
  k_T/k_n: 0.2485630622055631
  R_T/R_n: 1.0000000020127662
  R_n/(k_n r): 0.0012048613077063112  # breaking stretch of the result
  E r/k_n: 0.3875916725203844
  sigma_c r^2/R_n: 0.56237105417933864
  sigma_t r^2/R_n: 0.10925419413960508  # means over the fitting packings
target: {E: 19825.742948411196 MPa, nu: 0.20654478239999999, sigma_c: 34.797147052826659 MPa, sigma_t: 6.7069028958802095 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 20053.7133614384 MPa, std: 335.36970787275482 MPa, n: 3, values: [20426.429787021709, 19958.375424047117, 19776.334873246378]}
  nu: {mean: 0.20709494848709331, std: 0.0028647990971075619, n: 3, values: [0.20750826945578013, 0.20973063706636277, 0.20404593893913697]}
  sigma_c: {mean: 34.889339032191252 MPa, std: 0.38009205077059605 MPa, n: 3, values: [34.790581617374727, 34.5683730395928, 35.309062439606237]}
  sigma_t: {mean: 6.708477011680916 MPa, std: 0.38774229957230977 MPa, n: 3, values: [6.2948218743316255, 6.7669429903599463, 7.0636661703511772]}
errors: {E: 0.011498707191977875, nu: 0.00055016608709332337, sigma_c: 0.0026494120114111119, sigma_t: 0.00023470084853527418}  # verified means against targets; relative, nu absolute
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 19825.7429484112 MPa, std: 620.37731180735932 MPa, n: 3, values: [20279.102562575521, 20079.39303232991, 19118.733250328169]}
    nu: {mean: 0.20653061597042821, std: 0.0023241124548346562, n: 3, values: [0.20835546445966416, 0.20732228817150142, 0.20391409528011897]}
    sigma_c: {mean: 34.658921971714385 MPa, std: 1.1643757165596047 MPa, n: 3, values: [35.252128117272754, 35.40723547980064, 33.317402318069753]}
    sigma_t: {mean: 6.7333348002643847 MPa, std: 0.36497984754197893 MPa, n: 3, values: [6.6455881379698623, 6.42022678518485, 7.1341894776384391]}
verification:
  seeds: [1001, 1002, 1003]
cost:
  elastic_probes: 15  # small-strain UCS, unbreakable bonds
  strength_probes: 12  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 15
  laboratory_tests: 45  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 0  # of those, simulated by this invocation
  read_from_journal: 30
  dem_seconds: 728.57126110000013  # single-thread DEM time of all those tests
  wall_seconds: 0.012698104999999999  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: 0778e30
  date: 2026-12-14T05:32:57Z
  target_file: data/targets/roundtrip.yaml
  command: build/rockdem calibrate data/targets/roundtrip.yaml -o data/params/roundtrip.yaml --threads 2
