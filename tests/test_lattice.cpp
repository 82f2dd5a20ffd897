// Simple-cubic lattice in UCS: E = k_n / (2 r) in closed form and nu = 0.
#include <gtest/gtest.h>

#include "calibrate/lab_ucs.hpp"
#include "test_helpers.hpp"

using namespace rockdem;

TEST(Lattice, SimpleCubicModulusAndPoisson) {
  const auto config = ts::lab_config(R"(
material: {k_n: 1e6 N/m, k_T: 4e5 N/m, R_n: 1e9 N, R_T: 1e9 N, friction: 0.5, density: 2500 kg/m^3}
specimen: {packing: simple_cubic, shape: prism, width: 12 mm, height: 24 mm, radius: 1 mm}
loading: {strain_rate: 1, max_strain: 0.002}
output: {snapshot: false, plot: false}
)",
                                     calibrate::LabTest::kUcs);
  const auto r = calibrate::run_ucs(config);
  EXPECT_EQ(r.particles, 6 * 6 * 12);
  EXPECT_EQ(r.bonds, 3 * 6 * 6 * 12 - 2 * 6 * 12 - 6 * 6);  // nearest neighbours only
  const double closed_form = 1e6 / (2 * 1e-3);
  EXPECT_NEAR(r.E, closed_form, 0.01 * closed_form);
  EXPECT_NEAR(r.nu, 0.0, 0.01);
  // Platen strain includes the sphere-platen contacts in series: it must read softer.
  EXPECT_LT(r.E_platen, r.E);
}
