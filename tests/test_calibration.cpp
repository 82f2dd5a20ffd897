// Calibration: the journal, the response curves, and a round trip through the whole driver.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "calibrate/calibration.hpp"
#include "calibrate/journal.hpp"
#include "calibrate/response_model.hpp"
#include "test_helpers.hpp"

using namespace rockdem::calibrate;

TEST(Journal, RecordsSurviveReopeningAndTornLinesAreIgnored) {
  const auto dir = ts::scratch("journal");
  const std::string path = (dir / "j.journal").string();
  {
    Journal j(path);
    j.record("a s=0.1", {1.0, 0.123456789012345678, -3e-9});
    j.record("b s=0.2", {2.0});
  }
  // A kill -9 in the middle of a write leaves a line without its count and terminator.
  std::ofstream(path, std::ios::app) << "c s=0.3\t4 5";
  Journal j(path);
  EXPECT_EQ(j.size(), 2u);
  const auto a = j.find("a s=0.1");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ((*a)[1], 0.123456789012345678);  // bit-exact round trip
  EXPECT_EQ((*a)[2], -3e-9);
  EXPECT_FALSE(j.find("c s=0.3").has_value());
  j.record("c s=0.3", {4.0, 5.0});  // appended after the torn fragment, on its own line
  Journal again(path);
  EXPECT_EQ(again.size(), 3u);
  EXPECT_EQ((*again.find("c s=0.3"))[1], 5.0);
}

TEST(ResponseCurve, RecoversTheCoefficientsOfItsOwnForm) {
  // nu(s) = (c - s)/(a + b s) with a = 3.2, b = 0.8, c = 1.05.
  std::vector<CurvePoint> nu, strength;
  for (double s : {0.05, 0.1, 0.2, 0.4, 0.8}) nu.push_back({s, (1.05 - s) / (3.2 + 0.8 * s), 1.0});
  ResponseCurve poisson(ResponseCurve::Form::kPoisson);
  poisson.fit(nu);
  for (double s : {0.07, 0.3, 0.9}) EXPECT_NEAR(poisson(s), (1.05 - s) / (3.2 + 0.8 * s), 1e-6);
  for (double q : {0.5, 1.0, 2.0, 4.0})
    strength.push_back({q, 0.6 * (1.0 - std::exp(-1.3 * q)), 1.0});
  ResponseCurve curve(ResponseCurve::Form::kStrength);
  curve.fit(strength);
  EXPECT_NEAR(curve.coefficients()[0], 0.6, 1e-6);
  EXPECT_NEAR(curve.coefficients()[1], 1.3, 1e-5);
}

TEST(ResponseCurve, FewPointsMoveOnlyTheScale) {
  ResponseCurve modulus(ResponseCurve::Form::kModulus);
  const double shape_at_half = modulus(0.5) / modulus.coefficients()[0];
  modulus.fit({{0.5, 0.4, 1.0}});
  EXPECT_NEAR(modulus(0.5), 0.4, 1e-9);
  EXPECT_NEAR(modulus(0.5) / modulus.coefficients()[0], shape_at_half, 1e-12);
}
