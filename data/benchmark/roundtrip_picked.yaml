# The round-trip benchmark's picked micro-parameters (scripts/roundtrip-benchmark.sh), in the
# PARAMS.yaml layout so that `rockdem verify` can simulate the macro properties they give.
# The target below is a placeholder that `verify` compares against; the benchmark replaces it
# with the measured properties before calibrating from them.
rock: roundtrip-picked
status: unverified
material:
  k_n: 9.0e7 N/m
  k_T: 2.25e7 N/m        # k_T/k_n = 0.25
  R_n: 160 N
  R_T: 240 N             # R_T/R_n = 1.5
  friction: 0.5
  density: 2600 kg/m^3
specimen:
  radius: 1.785714286 mm # 50 mm / (2 x 14), the calibration's default
  radius_ratio: 1.5
  resolution: 14
  bond_gap: 0.1
damping: {local: 0.7}
loading: {dimensionless_rate: 0.008, approach_factor: 4, control: ramp}  # the calibration defaults
time_step: {safety: 0.9, estimate: spectral}  # the calibration default since stop 47
target: {E: 20000 MPa, nu: 0.2, sigma_c: 100 MPa, sigma_t: 20 MPa}
fitting: {seeds: [1, 2, 3]}
verification: {seeds: [1001, 1002, 1003]}
