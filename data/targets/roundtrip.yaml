# The round-trip benchmark's target: the properties that data/benchmark/roundtrip_picked.yaml
# gives on packings 1001-1003 (made by scripts/roundtrip-benchmark.sh).
rock: roundtrip
target: {E: 19825.742948411196 MPa, nu: 0.2065447824, sigma_c: 34.797147052826659 MPa, sigma_t: 6.7069028958802095 MPa}
density: 2600 kg/m^3
radius: 1.785714286 mm
