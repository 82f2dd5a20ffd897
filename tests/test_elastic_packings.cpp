// E and ν carried from the full tests to more packings of elastic-only tests
// (calibrate/elastic_packings.hpp): which packings, the carry itself, and a calibration and
// verification that use it.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "calibrate/calibration.hpp"
#include "calibrate/elastic_packings.hpp"
#include "calibrate/params_file.hpp"
#include "io/config_node.hpp"
#include "test_helpers.hpp"

using namespace rockdem::calibrate;
using Seeds = std::vector<std::uint64_t>;

TEST(ElasticPackings, SeedsContinueAfterTheFullOnesAndAvoidTheOtherSide) {
  EXPECT_EQ(elastic_seeds({1, 2, 3}, 6, {4, 6}), (Seeds{1, 2, 3, 5, 7, 8}));
  EXPECT_EQ(elastic_seeds({3, 1}, 4, {}), (Seeds{3, 1, 4, 5}));   // after the largest, in order
  EXPECT_EQ(elastic_seeds({1, 2, 3}, 2, {4}), (Seeds{1, 2, 3}));  // no more than the full ones
  EXPECT_EQ(elastic_seeds({1, 2, 3}, 0, {4}), (Seeds{1, 2, 3}));
  EXPECT_THROW(
      elastic_seeds({static_cast<std::uint64_t>(rockdem::calibrate::kMaxPackingSeed)}, 2, {}),
      std::invalid_argument);

  // The two sides never share a packing, whichever seeds the target names.
  CalibrationSetup s;
  s.elastic_packings = 5;
  const ElasticSeeds e = elastic_seeds_for(s, {1, 2, 3}, {4, 5});
  EXPECT_EQ(e.fitting, (Seeds{1, 2, 3, 6, 7}));
  EXPECT_EQ(e.verification, (Seeds{4, 5, 8, 9, 10}));
  for (auto seed : e.verification)
    EXPECT_EQ(std::count(e.fitting.begin(), e.fitting.end(), seed), 0) << seed;
  s.elastic_packings = 0;
  EXPECT_EQ(elastic_seeds_for(s, {1, 2, 3}, {4, 5}).verification, (Seeds{4, 5}));
}

TEST(ElasticPackings, CarryIsTheRatioEstimateOnTheSharedPackings) {
  Statistic E, nu;
  // Full tests on two packings, elastic ones on those two and two more.
  const ElasticCarry c = carry_to_elastic_packings({10.89, 13.31}, {0.21, 0.23}, {10, 12, 14, 8},
                                                   {0.20, 0.20, 0.25, 0.19}, &E, &nu);
  EXPECT_NEAR(c.modulus_factor, 12.1 / 11.0, 1e-12);
  EXPECT_NEAR(c.poisson_offset, 0.02, 1e-12);
  ASSERT_EQ(E.n, 4);
  EXPECT_NEAR(E.values[2], 14 * 1.1, 1e-12);
  // mean_full(2) x mean_elastic(4) / mean_elastic(2) and mean_full + the elastic means' change
  EXPECT_NEAR(E.mean, 12.1 * 11.0 / 11.0, 1e-12);
  EXPECT_NEAR(nu.mean, 0.22 + (0.21 - 0.20), 1e-12);
  EXPECT_NEAR(E.std, 1.1 * 2.581988897471611, 1e-9);  // the elastic values' scatter, scaled
  EXPECT_THROW(carry_to_elastic_packings({1, 2}, {0.2, 0.2}, {1}, {0.2}, &E, &nu),
               std::invalid_argument);
  EXPECT_THROW(carry_to_elastic_packings({}, {}, {1}, {0.2}, &E, &nu), std::invalid_argument);
}

// A small calibration (8 particles across, one fitting and one verification packing, R_T/R_n
// fixed, one strength round) with E and ν on four packings a side. The fit's k_n comes from
// the carried E, so the carried fitting mean is the target exactly; the verification's first
// carried value is its full test's own E; its mean is the ratio estimate over elastic-only
// tests that a separate run reproduces at the strain the fit chose from its own sigma_c / E;
// PARAMS.yaml keeps all of it and reads back.
TEST(ElasticPackings, CalibrationFitsAndVerifiesEOnTheElasticPackings) {
  CalibrationOptions options;
  CalibrationSetup& s = options.setup;
  s.radius = 1e-3;
  s.resolution = 8;
  s.density = 2500;
  s.elastic_packings = 4;
  options.fit_seeds = {7};
  options.verify_seeds = {8};
  options.max_elastic_rounds = 1;
  options.max_strength_rounds = 1;
  CalibrationTarget target;
  target.rock = "elastic-packings";
  target.E = 20e9;
  target.nu = 0.2;
  target.sigma_c = 60e6;
  target.sigma_t = 12e6;
  target.density = s.density;
  target.strength_ratio = 1.0;
  target.elastic_packings = 4;
  const auto dir = ts::scratch("elastic-packings");
  Journal journal((dir / "params.yaml.journal").string());
  const CalibrationOutcome out = calibrate(target, options, journal);

  EXPECT_EQ(out.fitted.elastic.seeds, (Seeds{7, 9, 10, 11}));
  EXPECT_EQ(out.verified.elastic.seeds, (Seeds{8, 12, 13, 14}));
  ASSERT_EQ(out.fitted.E.n, 4);
  EXPECT_NEAR(out.fitted.E.mean / target.E, 1.0, 1e-9);
  EXPECT_EQ(out.fitted.sigma_c.n, 1);  // the strengths stay on the full runs

  // The elastic packings strain to 40 % of the fit's own sigma_c / E, from its final probe.
  const ProbeRecord* last = nullptr;
  for (const auto& p : out.probes)
    if (p.kind == ProbeKind::kStrength) last = &p;
  ASSERT_NE(last, nullptr);
  EXPECT_NEAR(out.elastic_packing_strain /
                  (0.4 * last->mean.compressive / last->mean.modulus * last->stretch),
              1.0, 1e-12);
  EXPECT_NE(out.elastic_packing_strain, elastic_strain_for(target));

  CalibrationSetup measured = s;
  measured.elastic_strain = elastic_strain_for(target);
  measured.elastic_packing_strain = out.elastic_packing_strain;
  const Achieved full = verify(measured, out.micro, {8}, journal, nullptr, nullptr, {});
  ASSERT_EQ(out.verified.E.n, 4);
  EXPECT_NEAR(out.verified.E.values[0] / full.E.mean, 1.0, 1e-12);
  EXPECT_NEAR(out.verified.nu.values[0] - full.nu.mean, 0.0, 1e-12);
  EXPECT_EQ(out.verified.sigma_c.mean, full.sigma_c.mean);
  std::vector<double> elastic;
  for (auto seed : out.verified.elastic.seeds)
    elastic.push_back(
        run_probe(elastic_packing_setup(measured), out.micro, seed, ProbeKind::kElastic, journal)
            .response.modulus *
        out.micro.k_n / s.radius);
  const double elastic_mean = (elastic[0] + elastic[1] + elastic[2] + elastic[3]) / 4;
  EXPECT_NEAR(out.verified.E.mean / (full.E.mean * elastic_mean / elastic[0]), 1.0, 1e-12);
  EXPECT_NEAR(out.verified.elastic.modulus_factor, full.E.mean / elastic[0], 1e-12);
  // That the elastic test tracks the full test on the same packing is checked where it holds,
  // 12 across (Skips.ElasticOnlyProbeGivesTheFullTestsModulus); these 8-across specimens
  // differ by 5 % (docs/calibration.md, "Elastic packings").
  EXPECT_NE(elastic[1], elastic[0]);  // and other packings are other packings
  // Four elastic runs a side beyond the elastic search's, each counted once.
  int searched = 0;
  for (const auto& p : out.probes) searched += p.kind == ProbeKind::kElastic ? p.packings : 0;
  EXPECT_EQ(out.elastic_runs, searched + 8);

  const std::string path = (dir / "params.yaml").string();
  write_params(path, target, options, out, {"target.yaml", "rockdem calibrate", 1, 1.0});
  const ParamsFile back = read_params(rockdem::io::ConfigNode::load_file(path));
  EXPECT_EQ(back.setup.elastic_packings, 4);
  EXPECT_EQ(back.setup.elastic_packing_strain, out.elastic_packing_strain);
  EXPECT_EQ(back.fit_elastic_seeds, out.fitted.elastic.seeds);
  EXPECT_EQ(back.verified.elastic.seeds, out.verified.elastic.seeds);
  ASSERT_EQ(back.verified.E.n, 4);
  EXPECT_NEAR(back.verified.E.mean / out.verified.E.mean, 1.0, 1e-12);
  EXPECT_EQ(back.verified.sigma_c.n, 1);
  // A fixed R_T/R_n is written (strength_ratio_fixed) and read back, not refused.
  EXPECT_EQ(back.target.strength_ratio, 1.0);
}
