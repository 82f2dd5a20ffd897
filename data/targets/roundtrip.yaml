# The round-trip benchmark's target: the properties that data/benchmark/roundtrip_picked.yaml
# gives on packings 1001-1003 at the dimensionless rate 8e-3 (made by scripts/roundtrip-benchmark.sh).
rock: roundtrip
target: {E: 19822.950144529106 MPa, nu: 0.2065523448, sigma_c: 34.836643022627072 MPa, sigma_t: 6.7125613880683552 MPa}
density: 2600 kg/m^3
radius: 1.785714286 mm
