rock: roundtrip-picked
params: /work/main/data/benchmark/roundtrip_picked.yaml
within_tolerance: false
seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008]
loading: {dimensionless_rate: 0.008, file_rate: 0.008}  # the strength tests' rate here and in the file
achieved:
  E: {mean: 19519.046064386264 MPa, std: 509.43537303011345 MPa, n: 8, values: [20103.27565, 19657.92818, 19475.92747, 20248.84031, 18940.2033, 19560.21767, 18763.18169, 19402.79424]}
  nu: {mean: 0.2063026949, std: 0.002825936502, n: 8, values: [0.2070369896, 0.2095077771, 0.2037756895, 0.2052764244, 0.2032104156, 0.2064961523, 0.2110870996, 0.2040310112]}
  sigma_c: {mean: 34.670984576038585 MPa, std: 0.90833483200055831 MPa, n: 8, values: [36.09095776, 34.09613655, 34.11961295, 36.04172067, 34.11596915, 33.89487321, 34.13023992, 34.8783664]}
  sigma_t: {mean: 6.4994668918682041 MPa, std: 0.62347838473978512 MPa, n: 8, values: [6.464930343, 6.698923947, 7.074121215, 6.280706253, 5.263186455, 6.997622308, 7.109050067, 6.107194547]}
target: {E: 20000 MPa, nu: 0.2, sigma_c: 100 MPa, sigma_t: 20 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.03, sigma_t: 0.03}  # relative, nu absolute
errors: {E: -0.02404769678, nu: 0.006302694913, sigma_c: -0.6532901542, sigma_t: -0.6750266554}
noise:
  E: {scatter: 0.02547176865, std_error: 0.0172444689, z: -1.394516521, packings_needed: 13}
  nu: {scatter: 0.002825936502, std_error: 0.001913168056, z: 3.294375993, packings_needed: 2}
  sigma_c: {scatter: 0.00908334832, std_error: 0.006149455883, z: -106.2354404, packings_needed: 2}
  sigma_t: {scatter: 0.03117391924, std_error: 0.02110484309, z: -31.98444321, packings_needed: 9}  # scatter per packing and the error's standard error, relative (nu absolute); z = error/std_error; packings_needed: fitting and verification packings each for two standard errors within the tolerance (docs/calibration.md, "Verification noise")
provenance: {rockdem: 0.1.0, commit: f5bc20a, date: 2026-12-24T14:44:25Z}
