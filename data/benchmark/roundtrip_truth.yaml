rock: roundtrip-picked
params: /work/main/data/benchmark/roundtrip_picked.yaml
within_tolerance: false
seeds: [1001, 1002, 1003]
achieved:
  E: {mean: 19825.742948411196 MPa, std: 325.94366276134588 MPa, n: 3, values: [20173.48511, 19776.55471, 19527.18902]}
  nu: {mean: 0.2065447824, std: 0.002747356427, n: 3, values: [0.2070201818, 0.2090234154, 0.2035907498]}
  sigma_c: {mean: 34.797147052826659 MPa, std: 0.99753380256617474 MPa, n: 3, values: [35.94004482, 34.10155226, 34.34984408]}
  sigma_t: {mean: 6.7069028958802095 MPa, std: 0.29841340568785224 MPa, n: 3, values: [6.450576184, 6.635634502, 7.034498003]}
target: {E: 20000 MPa, nu: 0.2, sigma_c: 100 MPa, sigma_t: 20 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.03, sigma_t: 0.03}  # relative, nu absolute
errors: {E: -0.008712852579, nu: 0.006544782357, sigma_c: -0.6520285295, sigma_t: -0.6646548552}
provenance: {rockdem: 0.1.0, commit: 0778e30, date: 2026-12-14T05:15:34Z}
