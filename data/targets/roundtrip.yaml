# The round-trip benchmark's target: the properties that data/benchmark/roundtrip_picked.yaml
# gives on packings 1001-1008 with the calibration's defaults (made by
# scripts/roundtrip-benchmark.sh; eight fitting and eight verification packings:
# docs/calibration.md, "Verification noise").
rock: roundtrip
target: {E: 19518.954083680837 MPa, nu: 0.2063026835, sigma_c: 34.951655823065146 MPa, sigma_t: 6.3551736498108777 MPa}
density: 2600 kg/m^3
radius: 1.785714286 mm
seeds: [1, 2, 3, 4, 5, 6, 7, 8]
verification_seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008]
