# The round-trip benchmark's target: the properties that data/benchmark/roundtrip_picked.yaml
# gives on packings 1001-1008 at the dimensionless rate 8e-3 with the ramp loading control and,
# since stop 51, the spectral time step, the calibration's defaults (made by
# scripts/roundtrip-benchmark.sh; eight fitting and eight verification packings:
# docs/calibration.md, "Verification noise").
rock: roundtrip
target: {E: 19519.046064386264 MPa, nu: 0.2063026949, sigma_c: 34.670984576038585 MPa, sigma_t: 6.4994668918682041 MPa}
density: 2600 kg/m^3
radius: 1.785714286 mm
seeds: [1, 2, 3, 4, 5, 6, 7, 8]
verification_seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008]
