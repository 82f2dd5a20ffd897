// Probes and verification runs with several Brazilian discs per packing
// (CalibrationSetup::discs_per_packing): sigma_t is the mean of the discs' own tests, the UCS
// is untouched, every disc is counted, and the journal keeps one disc and several apart.
#include <gtest/gtest.h>

#include "calibrate/lab_brazilian.hpp"
#include "calibrate/probe.hpp"
#include "test_helpers.hpp"

using namespace rockdem;

namespace {

calibrate::CalibrationSetup small_setup(int discs) {
  calibrate::CalibrationSetup s;
  s.radius = 0.5e-3;
  s.resolution = 8;
  s.density = 2500;
  s.dimensionless_rate = 1e-2;
  s.discs_per_packing = discs;
  return s;
}

const calibrate::MicroParameters kMicro{5e7, 0.3 * 5e7, 50.0, 200.0, 0.5};
constexpr std::uint64_t kSeed = 1;

// The discs run on their own, by the lab's Brazilian test, as a user would run them: the mean
// of those that split from their centre, or of all if none did [Pa].
double mean_of_discs(const calibrate::CalibrationSetup& s, calibrate::ProbeKind kind) {
  double sum = 0.0, all = 0.0;
  int split = 0;
  for (int k = 0; k < s.discs_per_packing; ++k) {
    const auto disc = calibrate::run_brazilian(calibrate::lab_config_for(
        s, kMicro, calibrate::disc_seed(kSeed, k), calibrate::LabTest::kBrazilian, kind));
    if (disc.centre_split) sum += disc.sigma_t, ++split;
    all += disc.sigma_t;
  }
  return split > 0 ? sum / split : all / s.discs_per_packing;
}

}  // namespace

TEST(Probe, DiscSeedsKeepTheFirstDiscOnThePackingAndTheOthersApart) {
  EXPECT_EQ(calibrate::disc_seed(7, 0), 7u);
  EXPECT_NE(calibrate::disc_seed(7, 1), calibrate::disc_seed(8, 0));
  EXPECT_NE(calibrate::disc_seed(7, 1), calibrate::disc_seed(7, 2));
  EXPECT_NE(calibrate::disc_seed(1, 1), 1001u);  // never a default verification seed
}

TEST(Probe, SharedPackingNamesAVerificationDiscThatIsAFittingPacking) {
  EXPECT_EQ(calibrate::shared_packing({1, 2, 3}, {1001, 1002}, 6), "");
  EXPECT_EQ(calibrate::shared_packing({1, 2}, {2}, 1),
            "disc 0 of seed 2 is packing 2, also disc 0 of fitting seed 2");
  // seed 5's second disc is the packing 1,000,000,005: fitting seed 1,000,000,005 itself.
  EXPECT_EQ(calibrate::shared_packing({1'000'000'005}, {5}, 2),
            "disc 1 of seed 5 is packing 1000000005, also disc 0 of fitting seed 1000000005");
  EXPECT_EQ(calibrate::shared_packing({1'000'000'005}, {5}, 1), "");
}

TEST(Probe, SeveralDiscsAverageTheirTensileStrengthsAndLeaveTheUcsAlone) {
  const auto one = small_setup(1), three = small_setup(3);
  calibrate::Journal journal("");
  const auto single =
      calibrate::run_probe(one, kMicro, kSeed, calibrate::ProbeKind::kStrength, journal);
  const auto averaged =
      calibrate::run_probe(three, kMicro, kSeed, calibrate::ProbeKind::kStrength, journal);
  EXPECT_FALSE(averaged.from_journal);  // a different key from the one-disc probe
  EXPECT_EQ(single.dem_runs, 2);
  EXPECT_EQ(averaged.dem_runs, 4);
  EXPECT_EQ(averaged.response.compressive, single.response.compressive);
  EXPECT_EQ(averaged.response.modulus, single.response.modulus);
  const double r2_over_Rn = one.radius * one.radius / kMicro.R_n;
  EXPECT_NEAR(single.response.tensile,
              mean_of_discs(one, calibrate::ProbeKind::kStrength) * r2_over_Rn, 1e-12);
  const double mean = mean_of_discs(three, calibrate::ProbeKind::kStrength) * r2_over_Rn;
  EXPECT_NEAR(averaged.response.tensile, mean, 1e-12 * mean);
  EXPECT_NE(averaged.response.tensile, single.response.tensile);  // the discs differ
}

TEST(Probe, VerificationAveragesTheDiscsAndWritesEachOne) {
  const auto three = small_setup(3);
  calibrate::Journal journal("");
  const auto dir = ts::scratch("probe-discs");
  const auto v =
      calibrate::run_verification(three, kMicro, kSeed, journal, (dir / "seed3").string());
  const double mean = mean_of_discs(three, calibrate::ProbeKind::kVerify);
  EXPECT_NEAR(v.sigma_t, mean, 1e-12 * mean);
  EXPECT_EQ(v.tests_run, 4);  // the UCS and three discs
  EXPECT_TRUE(std::filesystem::exists(dir / "seed3_brazilian.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir / "seed3_brazilian_disc3.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir / "seed3_brazilian_disc4.yaml"));
  const auto again = calibrate::run_verification(three, kMicro, kSeed, journal);
  EXPECT_TRUE(again.from_journal());
  EXPECT_EQ(again.tests_run, 0);
  EXPECT_EQ(again.sigma_t, v.sigma_t);
}

// A disc that does not split from its centre measured no tensile strength: a probe's sigma_t
// is the mean of the discs that did, with the others counted and journaled; where none did,
// the mean of all.
TEST(Probe, DiscsThatDoNotSplitFromTheCentreAreLeftOut) {
  auto s = small_setup(3);
  const calibrate::MicroParameters crushing{5e7, 0.4 * 5e7, 50.0, 50.0, 0.5};  // R_T = R_n
  std::vector<calibrate::LabResult> discs;
  for (int k = 0; k < s.discs_per_packing; ++k)
    discs.push_back(calibrate::run_brazilian(calibrate::lab_config_for(
        s, crushing, calibrate::disc_seed(kSeed, k), calibrate::LabTest::kBrazilian,
        calibrate::ProbeKind::kStrength)));
  double sum = 0.0, all = 0.0;
  int split = 0;
  for (const auto& d : discs) {
    if (d.centre_split) sum += d.sigma_t, ++split;
    all += d.sigma_t;
  }
  const auto dir = ts::scratch("probe-off-centre");
  calibrate::Journal journal((dir / "journal").string());
  const auto probe =
      calibrate::run_probe(s, crushing, kSeed, calibrate::ProbeKind::kStrength, journal);
  ASSERT_GT(s.discs_per_packing - split, 0) << "no disc crushed: the test shows nothing";
  EXPECT_EQ(probe.off_centre_discs, s.discs_per_packing - split);
  const double r = s.radius;
  const double expected = split > 0 ? sum / split : all / s.discs_per_packing;
  EXPECT_NEAR(probe.response.tensile * crushing.R_n / (r * r), expected, 1e-9 * expected);
  // Read back from the journal, the count comes with it.
  calibrate::Journal again((dir / "journal").string());
  const auto read =
      calibrate::run_probe(s, crushing, kSeed, calibrate::ProbeKind::kStrength, again);
  EXPECT_TRUE(read.from_journal);
  EXPECT_EQ(read.off_centre_discs, probe.off_centre_discs);
}
