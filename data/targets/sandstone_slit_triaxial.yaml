# The calibrated slit sandstone's target (data/targets/sandstone_slit.yaml) with a fifth
# property: the peak axial stress at sigma_3 = 5 MPa from Hoek-Brown with m = 17, the typical
# intact sandstone value (Marinos & Hoek 2000: 17 +- 4). The seed paper has no triaxial data,
# so this is a stated choice, not a measurement of the Sandvik rock. Everything else is the
# slit target's as it was at stop 32, at the default rate 8e-3 (the slit target runs at 4e-3
# since stop 36): with a copy of that calibration's journal only the sixteen confined prisms
# were new, and data/benchmark/sandstone_slit_triaxial_params.yaml is its result. Journals are
# not shipped (data/params/*.journal is ignored), so on a fresh clone this target runs the
# whole slit calibration at 8e-3 first (about 50 minutes on 2 cores) and then the prisms
# (docs/calibration.md, "Triaxial target").
rock: sandstone-sandvik-slit
target: {E: 18690 MPa, nu: 0.23, sigma_c: 127 MPa, sigma_t: 12 MPa}
triaxial: {sigma_3: 5 MPa, hoek_brown_m: 17}
density: 2500 kg/m^3
bond_gap: 0.8
slit_fraction: 0.7
friction: 1.0
rolling_friction: 1.0
discs_per_packing: 6
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
screening_packings: 4
verification_seeds: [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008,
                     1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016]
