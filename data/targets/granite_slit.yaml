# The representative granite of data/targets/granite.yaml (cases/disc_granite) with the opt-in
# slit-interface model of data/targets/sandstone_slit.yaml (docs/calibration.md, "Slit
# interfaces"). The plain model reaches sigma_c/sigma_t of about 5.65 at most against this
# rock's 15 (data/params/granite.yaml, unreachable). With the sandstone's 70 % of the pairs
# slit, single packings gave at most about 14 (14.0 at R_T/R_n = 4, 13.1 at 8); with 80 %,
# 16.0 at R_T/R_n = 3 and 16.6 at 4 (k_T/k_n 0.65; docs/calibration.md, "The slit granite").
# The sandstone's recipe otherwise: six Brazilian discs per packing seed, sixteen fitting
# packings screened on the first four, sixteen fresh packings for verification, all named
# before the run.
rock: granite-representative-slit
target: {E: 50 GPa, nu: 0.25, sigma_c: 150 MPa, sigma_t: 10 MPa}
density: 2650 kg/m^3
bond_gap: 0.8          # pairs up to 0.8 x their mean radius apart are bonded or slit
slit_fraction: 0.8     # of those, the fraction installed as slit interfaces
friction: 1.0          # Coulomb coefficient of slit and broken pairs
rolling_friction: 1.0  # their rolling resistance (material.rolling_friction)
discs_per_packing: 6   # Brazilian discs per packing seed; sigma_t is their mean
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
screening_packings: 4
verification_seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008,
                     1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016]
