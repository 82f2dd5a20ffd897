rock: roundtrip-picked
params: /work/main/data/benchmark/roundtrip_picked.yaml
within_tolerance: false
seeds: [1001, 1002, 1003]
achieved:
  E: {mean: 19822.950144529106 MPa, std: 346.4873867293058 MPa, n: 3, values: [20160.69723, 19839.81483, 19468.33837]}
  nu: {mean: 0.2065523448, std: 0.00269574319, n: 3, values: [0.2070930801, 0.2089367343, 0.20362722]}
  sigma_c: {mean: 34.836643022627072 MPa, std: 1.0845245199353446 MPa, n: 3, values: [36.08517864, 34.29641421, 34.12833622]}
  sigma_t: {mean: 6.7125613880683552 MPa, std: 0.35461161032626481 MPa, n: 3, values: [6.352286367, 6.724173451, 7.061224345]}
target: {E: 20000 MPa, nu: 0.2, sigma_c: 100 MPa, sigma_t: 20 MPa}
tolerance: {E: 0.02, nu: 0.01, sigma_c: 0.03, sigma_t: 0.03}  # relative, nu absolute
errors: {E: -0.008852492774, nu: 0.006552344819, sigma_c: -0.6516335698, sigma_t: -0.6643719306}
provenance: {rockdem: 0.1.0, commit: 5f9645a, date: 2026-12-15T05:58:57Z}
