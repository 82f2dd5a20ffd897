# The round-trip benchmark's target: the properties that data/benchmark/roundtrip_picked.yaml
# gives on packings 1001-1003 (made by scripts/roundtrip-benchmark.sh).
rock: roundtrip
target: {E: 19828.849071783414 MPa, nu: 0.2065385903, sigma_c: 34.521184249573786 MPa, sigma_t: 6.6678352577038353 MPa}
density: 2600 kg/m^3
radius: 1.785714286 mm
