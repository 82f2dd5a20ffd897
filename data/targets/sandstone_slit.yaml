# The seed paper's sandstone (data/targets/sandstone.yaml) with the opt-in slit-interface model
# (docs/calibration.md, "Slit interfaces"): 70 % of the pairs within a wide bonding gap are
# installed unbonded, bearing compression and friction but no tension. The plain model cannot
# reach this rock's sigma_c/sigma_t = 10.6; this one can. Its Brazilian strength scatters by
# about 12 % from disc to disc (only 30 % of the pairs are bonded) against about 4 % for
# sigma_c, so each packing seed gets six Brazilian discs (a disc costs a ninth of a UCS test),
# and it fits and verifies on sixteen packings each instead of three: on eight and eight (stop
# 26), two weak fitting packings left sigma_c 3.5 % high on the fresh ones, 1.7 standard errors.
rock: sandstone-sandvik-slit
target: {E: 18690 MPa, nu: 0.23, sigma_c: 127 MPa, sigma_t: 12 MPa}
density: 2500 kg/m^3
bond_gap: 0.8          # pairs up to 0.8 x their mean radius apart are bonded or slit
slit_fraction: 0.7     # of those, the fraction installed as slit interfaces
friction: 1.0          # Coulomb coefficient of slit and broken pairs
rolling_friction: 1.0  # their rolling resistance (material.rolling_friction)
discs_per_packing: 6   # Brazilian discs per packing seed; sigma_t is their mean
# Half the default rate: at 8e-3 this rock's strengths are 0.9 % (sigma_c) and 1.9 % (sigma_t)
# above their quasi-static values, and they stop moving by 4e-3 (docs/performance.md, "The slit
# rock's rate"; data/benchmark/calibration_rate_slit.csv).
dimensionless_rate: 4e-3
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
# The elastic search and the two initial strength probes run on packings 1-4 only: nu and
# E r/k_n scatter by 0.005 and 1.3 % per packing, and those strength probes only set the
# curves' slopes. Every strength round runs on all sixteen, and its means on 1-4 against all
# sixteen correct the screening probes for the draw of packings 1-4.
screening_packings: 4
verification_seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008,
                     1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016]
