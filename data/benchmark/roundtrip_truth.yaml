rock: roundtrip-picked
params: data/benchmark/roundtrip_picked.yaml
within_tolerance: false
seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008]
loading: {dimensionless_rate: 0.008, file_rate: 0.008}  # the strength tests' rate here and in the file
achieved:
  E: {mean: 19518.954083680837 MPa, std: 509.28482586705491 MPa, n: 8, values: [20103.27565, 19657.92818, 19475.92747, 20248.10447, 18940.2033, 19560.21767, 18763.18169, 19402.79424]}
  nu: {mean: 0.2063026835, std: 0.002825941256, n: 8, values: [0.2070369896, 0.2095077771, 0.2037756895, 0.2052763328, 0.2032104156, 0.2064961523, 0.2110870996, 0.2040310112]}
  sigma_c: {mean: 34.951655823065146 MPa, std: 0.90477565314156316 MPa, n: 8, values: [36.00597583, 34.02752153, 35.05301848, 36.45890725, 34.3542411, 34.16217513, 34.30637737, 35.2450299]}
  sigma_t: {mean: 6.3551736498108777 MPa, std: 0.61366560655721902 MPa, n: 8, values: [6.340919884, 6.488748834, 7.117235313, 5.598709125, 5.368815077, 6.873474884, 6.81367924, 6.239806842]}
target: {E: 20000 MPa, nu: 0.2, sigma_c: 100 MPa, sigma_t: 20 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.03, sigma_t: 0.03}  # relative, nu absolute
errors: {E: -0.02405229582, nu: 0.006302683459, sigma_c: -0.6504834418, sigma_t: -0.6822413175}
noise:
  E: {scatter: 0.02546424129, std_error: 0.01723937285, z: -1.395195523, packings_needed: 13}
  nu: {scatter: 0.002825941256, std_error: 0.001913171274, z: 3.294364464, packings_needed: 2}
  sigma_c: {scatter: 0.009047756531, std_error: 0.006125360128, z: -106.1951344, packings_needed: 2}
  sigma_t: {scatter: 0.03068328033, std_error: 0.02077267898, z: -32.84320324, packings_needed: 9}  # scatter per packing and the error's standard error, relative (nu absolute); z = error/std_error; packings_needed: fitting and verification packings each for two standard errors within the tolerance (docs/calibration.md, "Verification noise")
provenance: {rockdem: 0.1.0, commit: d15073b-dirty, date: 2026-12-25T11:47:06Z}
