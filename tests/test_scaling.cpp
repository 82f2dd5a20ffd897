// Huang's dimensional analysis, checked on the simulator itself. With the loading rate scaled
// so that the dimensionless rate (strain rate x length x sqrt(rho r / k_n)) is unchanged, a
// bigger, stiffer or denser specimen is an exact similarity transform of the original: the
// dimensionless response must agree to rounding. At a fixed slow rate (quasi-static) it agrees
// to within 1 %, so calibration may search the dimensionless space alone.
#include <gtest/gtest.h>

#include <cmath>

#include "calibrate/lab_ucs.hpp"
#include "calibrate/probe.hpp"
#include "calibrate/scaling.hpp"
#include "test_helpers.hpp"

using namespace rockdem;

namespace {

struct Scene {
  double radius_scale = 1, k_n = 5e6, density = 2500, strain_rate = 1.25;
};

calibrate::DimensionlessMacro elastic_ucs(const Scene& s) {
  auto c = ts::lab_config(
      "material: {k_n: 1 N/m, k_T: 1 N/m, R_n: 1e9 N, R_T: 1e9 N, friction: 0.5, density: 2500 "
      "kg/m^3}\n"
      "specimen: {shape: cylinder, diameter: 8 mm, height: 16 mm, radius: 0.5 mm, seed: 5}\n"
      "loading: {max_strain: 0.003}\n"
      "output: {snapshot: false, plot: false}\n",
      calibrate::LabTest::kUcs);
  c.material.k_n = s.k_n;
  c.material.k_T = 0.4 * s.k_n;
  c.material.density = s.density;
  c.loading.platen_stiffness = s.k_n;
  c.loading.strain_rate = s.strain_rate;
  c.specimen.radius *= s.radius_scale;
  c.specimen.container = c.specimen.container.scaled(s.radius_scale);
  const auto r = calibrate::run_ucs(c);
  return calibrate::to_dimensionless(r.E, r.nu, 0, 0, s.k_n, 1, r.mean_radius);
}

}  // namespace

TEST(Scaling, SimilarSpecimensGiveTheSameDimensionlessResponse) {
  const Scene base;
  const auto b = elastic_ucs(base);
  // Same dimensionless rate: strain rate ~ sqrt(k_n / (rho r)) / length.
  Scene bigger = base;
  bigger.radius_scale = 2;
  bigger.strain_rate = base.strain_rate / (2 * std::sqrt(2.0));
  Scene stiffer = base;
  stiffer.k_n = 4 * base.k_n;
  stiffer.strain_rate = 2 * base.strain_rate;
  Scene denser = base;
  denser.density = 4 * base.density;
  denser.strain_rate = 0.5 * base.strain_rate;
  for (const Scene& s : {bigger, stiffer, denser}) {
    const auto o = elastic_ucs(s);
    // Rounding differs (cell sizes, sample spacing); the rate effect it excludes is ~1 %.
    EXPECT_NEAR(o.modulus, b.modulus, 1e-5 * b.modulus);
    EXPECT_NEAR(o.poisson, b.poisson, 1e-5);
  }
}

TEST(Scaling, QuasiStaticResponseDoesNotDependOnStiffnessOrDensity) {
  const Scene base;
  const auto b = elastic_ucs(base);
  Scene stiffer = base;
  stiffer.k_n = 4 * base.k_n;  // same strain rate: a slower dimensionless rate
  Scene lighter = base;
  lighter.density = 0.25 * base.density;
  for (const Scene& s : {stiffer, lighter}) {
    const auto o = elastic_ucs(s);
    EXPECT_NEAR(o.modulus, b.modulus, 0.01 * b.modulus);
    EXPECT_NEAR(o.poisson, b.poisson, 0.005);
  }
}

TEST(Scaling, MicroParametersFromTargetsInvertTheScaling) {
  const calibrate::DimensionlessMicro point{0.4, 2.0, 0.5};
  const calibrate::DimensionlessMacro response{0.45, 0.16, 0.5, 0.12};
  const double r = 0.6e-3;
  const auto m = calibrate::micro_for_targets(point, response, 18.69e9, 12e6, r);
  const auto back =
      calibrate::to_dimensionless(18.69e9, 0.16, 0.5 * m.R_n / (r * r), 12e6, m.k_n, m.R_n, r);
  EXPECT_NEAR(back.modulus, 0.45, 1e-12);
  EXPECT_NEAR(back.tensile, 0.12, 1e-12);
  EXPECT_NEAR(back.compressive, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(m.k_T, 0.4 * m.k_n);
  EXPECT_DOUBLE_EQ(m.R_T, 2.0 * m.R_n);
}

// Strengths: with the breaking stretch beta = R_n / (k_n r) and the dimensionless rate held,
// four times k_n and R_n is the same motion scaled, so sigma r^2 / R_n agrees closely; a
// quarter of the stretch at the same k_n is a different material (docs/calibration.md).
TEST(Scaling, StrengthsScaleAtAFixedBreakingStretch) {
  calibrate::CalibrationSetup setup;
  setup.radius = 0.5e-3;
  setup.resolution = 8;
  setup.density = 2500;
  setup.dimensionless_rate = 1e-2;
  calibrate::Journal journal("");
  auto strengths = [&](double k_n, double R_n) {
    // R_T = 4 R_n, packing 1: a disc that splits from its centre, so that sigma_t is measured.
    const calibrate::MicroParameters m{k_n, 0.3 * k_n, R_n, 4.0 * R_n, 0.5};
    return calibrate::run_probe(setup, m, 1, calibrate::ProbeKind::kStrength, journal).response;
  };
  const auto base = strengths(5e7, 50.0);  // beta = 2e-3
  ASSERT_TRUE(std::isfinite(base.tensile));
  const auto stiffer = strengths(2e8, 200.0);
  const auto shorter = strengths(5e7, 12.5);  // beta = 5e-4
  EXPECT_NEAR(stiffer.compressive, base.compressive, 0.01 * base.compressive);
  EXPECT_NEAR(stiffer.tensile, base.tensile, 0.01 * base.tensile);
  EXPECT_NEAR(stiffer.modulus, base.modulus, 1e-3 * base.modulus);
  EXPECT_LT(shorter.compressive, 0.9 * base.compressive);
}
