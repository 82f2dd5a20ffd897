# Shortened variants of cases/sandstone (UCS, Brazilian, triaxial), replayed by
# tests/test_case_sandstone.cpp.
# Smaller specimens (about 500 spheres) loaded 4x faster than the case; everything else is
# the case's file. Tolerances are relative: particle and bond counts must match exactly (the
# packing is deterministic); E and nu come from the elastic branch and barely depend on
# floating-point details; the strengths come from a cascade of bond failures, so a different
# compiler or instruction set may move them a little.
# Regenerate after an intended change: ROCKDEM_REGENERATE=1 build/rockdem_tests --gtest_filter='CaseSandstone.*'
ucs:
  config: cases/sandstone/ucs.yaml
  overrides: {specimen.diameter: 8 mm, specimen.height: 16 mm, loading.strain_rate: 10, output.snapshot: false, output.plot: false}
  tolerance: {particles: 0, bonds: 0, E: 0.002, nu: 0.002, sigma_c: 0.03}
  expected: {particles: 521, bonds: 1681, E: 3815595554.798553, nu: 0.1740368069965296, sigma_c: 120753602.63108644}
brazilian:
  config: cases/sandstone/brazilian.yaml
  overrides: {specimen.diameter: 12 mm, specimen.height: 6 mm, loading.strain_rate: 10, output.snapshot: false, output.plot: false}
  tolerance: {particles: 0, bonds: 0, sigma_t: 0.03}
  expected: {particles: 439, bonds: 1421, sigma_t: 34693656.572697304}
triaxial:
  config: cases/sandstone/triaxial.yaml
  overrides: {specimen.width: 8 mm, specimen.height: 16 mm, loading.strain_rate: 10, output.snapshot: false, output.plot: false}
  tolerance: {particles: 0, bonds: 0, E: 0.002, nu: 0.002, sigma_1: 0.03, lateral_stress_at_peak: 0.02}
  expected: {particles: 664, bonds: 2205, E: 3843180252.9700751, nu: 0.17131798035021828, sigma_1: 158598726.80637664, lateral_stress_at_peak: 10009266.182931734}
