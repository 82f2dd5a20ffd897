# rockdem calibrate: micro-parameters fitted to data/targets/sandstone_slit.yaml
rock: sandstone-sandvik-slit
status: unverified
material:
  k_n: 33750308.008679524 N/m
  k_T: 20465568.080484442 N/m
  R_n: 215.33417751726134 N
  R_T: 491.75650923205149 N
  friction: 1
  rolling_friction: 1
  density: 2500 kg/m^3  # usable as the material: of a ucs, brazilian or cut config
specimen:
  radius: 0.0017857142857142859 m
  radius_ratio: 1.5
  resolution: 14  # particles across the specimen diameter, D/(2r)
  bond_gap: 0.80000000000000004
  slit_fraction: 0.69999999999999996  # bonded pairs installed as slit interfaces
  ucs: {shape: cylinder, diameter: 50 mm, height: 100 mm}
  brazilian: {shape: disc, diameter: 50 mm, height: 25 mm}
damping: {local: 0.69999999999999996, viscous: 0}
loading:
  dimensionless_rate: 0.0080000000000000002  # strain rate x H x sqrt(density r / k_n) x k_n r / R_n
  ucs_strain_rate: 0.78591597886187137 1/s
  brazilian_strain_rate: 1.5718319577237427 1/s
  approach_factor: 4
  elastic_rate: 0.0040000000000000001  # dimensionless rate of the elastic-only probes
time_step: {safety: 0.90000000000000002}
dimensionless:
  k_T/k_n: 0.6063816684345914
  R_T/R_n: 2.2836900063977628
  R_n/(k_n r): 0.0035729196716858137  # breaking stretch of the result
  E r/k_n: 0.98887986419018747
  sigma_c r^2/R_n: 1.8953758485449044
  sigma_t r^2/R_n: 0.17629124423356737  # means over the fitting packings
target: {E: 18690 MPa, nu: 0.23000000000000001, sigma_c: 127 MPa, sigma_t: 12 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.029999999999999999, sigma_t: 0.029999999999999999}  # relative, nu absolute
achieved:
  E: {mean: 18680.56243234485 MPa, std: 216.57337847763776 MPa, n: 6, values: [18769.932950006325, 18580.609131675683, 18860.185507991875, 18965.531054400384, 18451.463051130595, 18455.652898864231]}
  nu: {mean: 0.23114057313325151, std: 0.0026764025937252483, n: 6, values: [0.22797606773316823, 0.23458533210888002, 0.2283160774987664, 0.23272644703311154, 0.23039844869085385, 0.23284106573472907]}
  sigma_c: {mean: 132.06736723589842 MPa, std: 3.1583070426229529 MPa, n: 6, values: [129.73785178387371, 131.40665661175677, 136.40647523458438, 132.19556614536847, 127.85923325360737, 134.79842038619972]}
  sigma_t: {mean: 11.829742472632409 MPa, std: 1.8485054855572627 MPa, n: 6, values: [12.830775545482803, 14.235933667003682, 13.056640591515308, 10.672553334403743, 9.253379293915442, 10.929172403473487]}
errors: {E: -0.00050495279053774933, nu: 0.001140573133251499, sigma_c: 0.03990052941652289, sigma_t: -0.014188127280632457}  # verified means against targets; relative, nu absolute
fitting:
  seeds: [1, 2, 3, 4, 5, 6]
  achieved:
    E: {mean: 18690 MPa, std: 174.31023063500015 MPa, n: 6, values: [18484.124382306432, 18931.197878916308, 18495.322570885841, 18726.245040372043, 18799.34648379881, 18703.763643720573]}
    nu: {mean: 0.23023354506875263, std: 0.0031603676980518133, n: 6, values: [0.23440416338170672, 0.228528754994369, 0.23376192420220557, 0.22996390694009128, 0.22797613360879349, 0.22676638728534954]}
    sigma_c: {mean: 127.99245294203146 MPa, std: 5.9633028735832703 MPa, n: 6, values: [133.21591226500777, 135.28625007316799, 119.37942824336317, 123.25649557442586, 128.83348131989487, 127.98315017632912]}
    sigma_t: {mean: 11.904735833254167 MPa, std: 1.3251365784249372 MPa, n: 6, values: [11.634298174708894, 11.357184713195442, 10.885583844214208, 10.476971519926876, 13.538109272961721, 13.536267474517858]}
verification:
  seeds: [1001, 1002, 1003, 1004, 1005, 1006]
cost:
  elastic_probes: 42  # small-strain UCS, unbreakable bonds
  strength_probes: 24  # UCS + Brazilian to just past the peak
  verification_runs: 6  # full UCS + Brazilian
  full_runs: 30
  laboratory_tests: 102  # UCS and Brazilian tests used, journaled ones included
  simulated_now: 0  # of those, simulated by this invocation
  read_from_journal: 72
  dem_seconds: 3048.3062121220005  # DEM wall time of all those tests, summed; a test run alone uses every thread
  wall_seconds: 0.0072423210000000003  # this invocation
  threads: 2
provenance:
  rockdem: 0.1.0
  commit: 34ae592-dirty
  date: 2026-12-18T23:34:20Z
  target_file: data/targets/sandstone_slit.yaml
  command: build/rockdem calibrate data/targets/sandstone_slit.yaml -o data/params/sandstone_slit.yaml --threads 2
  inputs:
    data/targets/sandstone_slit.yaml: d693aa5883f840fd
  input_hash: dccd1ba2d7578f6b  # FNV-1a 64 of the input files and the command line
