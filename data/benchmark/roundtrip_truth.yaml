rock: roundtrip-picked
params: /work/main/data/benchmark/roundtrip_picked.yaml
within_tolerance: false
seeds: [1001, 1002, 1003]
achieved:
  E: {mean: 19828.849071783414 MPa, std: 325.47480243990304 MPa, n: 3, values: [20183.52343, 19759.16142, 19543.86236]}
  nu: {mean: 0.2065385903, std: 0.002805721105, n: 3, values: [0.2069884008, 0.2090922321, 0.203535138]}
  sigma_c: {mean: 34.521184249573786 MPa, std: 1.1518259415355063 MPa, n: 3, values: [35.82789949, 33.65317703, 34.08247623]}
  sigma_t: {mean: 6.6678352577038353 MPa, std: 0.33438089517780634 MPa, n: 3, values: [6.358509038, 6.622377028, 7.022619707]}
target: {E: 20000 MPa, nu: 0.2, sigma_c: 100 MPa, sigma_t: 20 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.03, sigma_t: 0.03}  # relative, nu absolute
errors: {E: -0.008557546411, nu: 0.006538590329, sigma_c: -0.6547881575, sigma_t: -0.6666082371}
provenance: {rockdem: 0.1.0, commit: ec41607, date: 2026-12-14T03:03:36Z}
