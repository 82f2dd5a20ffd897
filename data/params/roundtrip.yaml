# rockdem calibrate: micro-parameters fitted to data/targets/roundtrip.yaml
rock: roundtrip
status: calibrated
material:
  k_n: 91346005.825589925 N/m
  k_T: 22689636.774066374 N/m
  R_n: 195.70292627527465 N
  R_T: 201.43595429491504 N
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
  dimensionless_rate: 0.002  # strain rate x H x sqrt(density r / k_n) x k_n r / R_n
  ucs_strain_rate: 0.10643339132421568 1/s
  brazilian_strain_rate: 0.21286678264843137 1/s
  approach_factor: 4
time_step: {safety: 0.80000000000000004}
dimensionless:
  k_T/k_n: 0.24839221560916938
  R_T/R_n: 1.0292945441785391
  R_n/(k_n r): 0.0011997638835557817  # breaking stretch of the result
  E r/k_n: 0.38763226418491081
  sigma_c r^2/R_n: 0.56865275380439495
  sigma_t r^2/R_n: 0.1074277613396131  # means over the fitting packings
target: {E: 19828.849071783414 MPa, nu: 0.20653859029999999, sigma_c: 34.521184249573786 MPa, sigma_t: 6.6678352577038353 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 20080.446754545141 MPa, std: 328.65536489423306 MPa, n: 3, values: [20438.841480099614, 20009.32003715698, 19793.178746378828]}
  nu: {mean: 0.20710564581637875, std: 0.0028413365725036637, n: 3, values: [0.20755541260684987, 0.20969527408285091, 0.20406625075943544]}
  sigma_c: {mean: 35.16647499256203 MPa, std: 0.20612160294298246 MPa, n: 3, values: [35.381873065828721, 34.971089767024537, 35.146462144832853]}
  sigma_t: {mean: 6.7976089534566349 MPa, std: 0.45625779182864629 MPa, n: 3, values: [6.3608902900154352, 6.7607648773709288, 7.2711716929835397]}
errors: {E: 0.012688466277135158, nu: 0.00056705551637875606, sigma_c: 0.018692601572503076, sigma_t: 0.019462642782432704}  # verified means against targets; relative, nu absolute
fitting:
  seeds: [1, 2, 3]
  achieved:
    E: {mean: 19828.84907178341 MPa, std: 604.80189745216433 MPa, n: 3, values: [20266.807684155519, 20080.963732390137, 19138.775798804571]}
    nu: {mean: 0.20660055124948107, std: 0.0024209681628573538, n: 3, values: [0.20850890667757424, 0.2074154754306399, 0.20387727164022906]}
    sigma_c: {mean: 34.899605683210723 MPa, std: 1.0373557287569317 MPa, n: 3, values: [35.254830417979804, 35.712684210525943, 33.731302421126429]}
    sigma_t: {mean: 6.5931035857995894 MPa, std: 0.50106474868509376 MPa, n: 3, values: [6.6247160752124321, 6.0769810708603291, 7.0776136113260053]}
verification:
  seeds: [1001, 1002, 1003]
cost:
  elastic_probes: 15  # small-strain UCS, unbreakable bonds
  strength_probes: 9  # UCS + Brazilian to just past the peak
  verification_runs: 3  # full UCS + Brazilian
  full_runs: 12
  laboratory_tests: 39  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 6  # of those, simulated by this invocation
  read_from_journal: 24
  dem_seconds: 926.451650599  # single-thread DEM time of all those tests
  wall_seconds: 114.998570481  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: ec41607
  date: 2026-12-14T03:51:52Z
  target_file: data/targets/roundtrip.yaml
  command: build/rockdem calibrate data/targets/roundtrip.yaml -o data/params/roundtrip.yaml --threads 2
