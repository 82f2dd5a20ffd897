// Virtual laboratory: UCS and Brazilian on small random specimens.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <omp.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calibrate/flat_disc.hpp"
#include "calibrate/lab_brazilian.hpp"
#include "calibrate/lab_report.hpp"
#include "calibrate/lab_ucs.hpp"
#include "test_helpers.hpp"

using namespace rockdem;
using calibrate::LabTest;

namespace {

const std::string kMaterial =
    "material: {k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 86 N, friction: 0.5, density: "
    "2500 kg/m^3}\n";

calibrate::LabConfig small_ucs(const std::string& extra = "") {
  return ts::lab_config(
      kMaterial +
          "specimen: {shape: cylinder, diameter: 8 mm, height: 16 mm, radius: 0.5 mm, seed: 3}\n"
          "loading: {strain_rate: 10}\n"
          "output: {snapshot: false, plot: false}\n" +
          extra,
      LabTest::kUcs);
}

}  // namespace

TEST(Lab, UcsReachesPostPeakWithPlausibleProperties) {
  const auto r = calibrate::run_ucs(small_ucs());
  EXPECT_EQ(r.stop_reason, "post_peak");
  EXPECT_GT(r.particles, 500);
  EXPECT_GT(r.coordination, 5.0);
  EXPECT_GT(r.E, 1e9);
  EXPECT_GT(r.nu, 0.05);
  EXPECT_LT(r.nu, 0.45);
  EXPECT_GT(r.sigma_c, 10e6);
  EXPECT_GT(r.curve.back().tensile_breaks + r.curve.back().shear_breaks, 0);
  EXPECT_LT(r.curve.back().stress, 0.7 * r.sigma_c + 1e-9);
  EXPECT_GE(r.fit_last - r.fit_first, 10u);
  EXPECT_LE(r.dt, 0.9 * r.dt_critical * (1 + 1e-12));
}

TEST(Lab, SameSeedSameResultAnyThreadCount) {
  auto config = small_ucs("");
  config.kernel.parallel_threshold = 0;  // exercise the parallel loops even on a small specimen
  omp_set_num_threads(1);
  const auto a = calibrate::run_ucs(config);
  omp_set_num_threads(2);
  const auto b = calibrate::run_ucs(config);
  ASSERT_EQ(a.curve.size(), b.curve.size());
  for (std::size_t k = 0; k < a.curve.size(); ++k) EXPECT_EQ(a.curve[k].stress, b.curve[k].stress);
  EXPECT_EQ(a.E, b.E);
  EXPECT_EQ(a.sigma_c, b.sigma_c);
  EXPECT_EQ(a.breaks.size(), b.breaks.size());
  auto other = config;
  other.specimen.seed = 4;
  EXPECT_NE(calibrate::run_ucs(other).sigma_c, a.sigma_c);
}

// Flat joints run one interface per loop item, and sum their slip work and breaks in bond
// order afterwards: the thread count changes no bit either.
TEST(Lab, FlatJointsSameResultAnyThreadCount) {
  auto config = ts::lab_config(
      kMaterial +
          "specimen: {shape: cylinder, diameter: 5 mm, height: 10 mm, radius: 0.5 mm, seed: 3}\n"
          "loading: {strain_rate: 10}\n"
          "output: {snapshot: false, plot: false}\n",
      LabTest::kUcs);
  config.material.flat_joint_elements = 4;
  config.kernel.parallel_threshold = 0;
  omp_set_num_threads(1);
  const auto a = calibrate::run_ucs(config);
  omp_set_num_threads(2);
  const auto b = calibrate::run_ucs(config);
  EXPECT_EQ(a.stop_reason, "post_peak");
  ASSERT_EQ(a.curve.size(), b.curve.size());
  for (std::size_t k = 0; k < a.curve.size(); ++k) EXPECT_EQ(a.curve[k].stress, b.curve[k].stress);
  EXPECT_EQ(a.sigma_c, b.sigma_c);
  EXPECT_EQ(a.breaks.size(), b.breaks.size());
  EXPECT_EQ(a.energy.friction, b.energy.friction);
}

TEST(Lab, OutputSamplingDoesNotChangeTheLoading) {
  // The platen is controlled on the loading's own time scale, not at the output samples: with
  // a fast approach (which ends at the first break) 400 and 4,000 samples break the same bonds at
  // the same times. With loading.control: output_samples (every test before stop 43) coarse
  // sampling ran the approach on past the first break and moved the peak by a few per cent.
  auto coarse = small_ucs("");
  coarse.loading.approach_factor = 4.0;
  coarse.output.samples = 400;
  auto fine = coarse;
  fine.output.samples = 4000;
  const auto a = calibrate::run_ucs(coarse), b = calibrate::run_ucs(fine);
  ASSERT_GT(a.breaks.size(), 50u);
  const std::size_t common = std::min(a.breaks.size(), b.breaks.size());
  for (std::size_t k = 0; k < common; ++k) {
    ASSERT_EQ(a.breaks[k].time, b.breaks[k].time) << "break " << k;
    ASSERT_EQ(a.breaks[k].i, b.breaks[k].i) << "break " << k;
    ASSERT_EQ(a.breaks[k].j, b.breaks[k].j) << "break " << k;
  }
  EXPECT_EQ(a.approach_end_strain, b.approach_end_strain);
  EXPECT_GT(b.curve.size(), 5 * a.curve.size());
  // The peak is the largest sample, so it moves only as much as the sampling resolves it.
  EXPECT_NEAR(b.sigma_c, a.sigma_c, 0.02 * b.sigma_c);
  // The older control, which files calibrated before it keep, follows the sampling.
  coarse.loading.control = fine.loading.control = calibrate::LoadingControl::kOutputSamples;
  const auto c = calibrate::run_ucs(coarse), d = calibrate::run_ucs(fine);
  bool same = c.breaks.size() == d.breaks.size();
  for (std::size_t k = 0; same && k < c.breaks.size(); ++k)
    same = c.breaks[k].time == d.breaks[k].time;
  EXPECT_FALSE(same);
}

TEST(Lab, ElasticPropertiesAreQuasiStatic) {
  // Halving the default rate changes E and nu by well under 1 %.
  auto fast = small_ucs("");
  fast.loading.strain_rate = 2.5;
  fast.loading.max_strain = 0.004;
  auto slow = fast;
  slow.loading.strain_rate = 1.25;
  const auto a = calibrate::run_ucs(fast), b = calibrate::run_ucs(slow);
  EXPECT_NEAR(a.E, b.E, 0.01 * b.E);
  EXPECT_NEAR(a.nu, b.nu, 0.01);
}

TEST(Lab, BrazilianSplitsWithFiniteStrength) {
  const auto config = ts::lab_config(
      kMaterial +
          "specimen: {shape: disc, diameter: 12 mm, height: 6 mm, radius: 0.5 mm, seed: 2}\n"
          "loading: {strain_rate: 10, max_strain: 0.1}\n"
          "output: {snapshot: false, plot: false}\n",
      LabTest::kBrazilian);
  const auto r = calibrate::run_brazilian(config);
  EXPECT_EQ(r.stop_reason, "post_peak");
  EXPECT_TRUE(std::isfinite(r.sigma_t));
  EXPECT_GT(r.sigma_t, 1e6);
  // The centre's stress on 20-degree flats: 0.960 of the point-load formula's.
  EXPECT_NEAR(r.sigma_t,
              0.96029 * 2 * r.peak_force / (M_PI * r.container.diameter * r.container.height),
              2e-5 * r.sigma_t);
  EXPECT_GT(r.breaks.size(), 0u);
}

TEST(Lab, ResultFilesAreComplete) {
  auto config = small_ucs("");
  config.loading.max_strain = 0.004;
  config.output.snapshot = true;
  const auto r = calibrate::run_ucs(config);
  const auto dir = ts::scratch("lab-files");
  const std::string path = (dir / "ucs.yaml").string();
  calibrate::write_lab_result(path, config, r, {"<test>", 1, "test", {}});
  const YAML::Node y = YAML::LoadFile(path);
  for (const char* key :
       {"E", "nu", "sigma_c", "particles", "bonds", "steps", "dt", "wall_seconds", "files"})
    EXPECT_TRUE(y[key].IsDefined()) << key;
  EXPECT_NEAR(y["E"].as<double>(), r.E, 1e-9 * r.E);
  EXPECT_EQ(y["particles"].as<int>(), r.particles);
  for (const char* f :
       {"ucs_curve.csv", "ucs_breaks.csv", "ucs_final.h5", "ucs_final.xdmf", "ucs_peak.xdmf"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  // The snapshot holds one row per particle, and the XDMF points ParaView at it.
  H5::H5File h5((dir / "ucs_final.h5").string(), H5F_ACC_RDONLY);
  hsize_t dims[2];
  h5.openDataSet("position").getSpace().getSimpleExtentDims(dims);
  EXPECT_EQ(dims[0], static_cast<hsize_t>(r.particles));
  EXPECT_EQ(dims[1], 3u);
  std::stringstream xdmf;
  xdmf << std::ifstream(dir / "ucs_final.xdmf").rdbuf();
  EXPECT_NE(xdmf.str().find("TopologyType=\"Polyvertex\" NumberOfElements=\"" +
                            std::to_string(r.particles) + "\""),
            std::string::npos);
  EXPECT_NE(xdmf.str().find("ucs_final.h5:/position"), std::string::npos);
}

TEST(Lab, BrazilianFailureStartsAtTheCentreWhenShearIsStronger) {
  // With R_T = 3 R_n the bonded assembly's shear strength exceeds the stress concentration
  // under the 20-degree flats: the damage before the peak gathers in the centre (a uniform
  // spread would put 25 % of it within R/2). With R_T = R_n it gathers under the flats.
  const auto config = ts::lab_config(
      "material: {k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 258 N, friction: 0.5, density: "
      "2500 kg/m^3}\n"
      "specimen: {shape: disc, diameter: 20 mm, height: 10 mm, radius: 0.5 mm, seed: 1}\n"
      "loading: {strain_rate: 10, max_strain: 0.1}\n"
      "output: {snapshot: false, plot: false}\n",
      LabTest::kBrazilian);
  const auto r = calibrate::run_brazilian(config);
  EXPECT_GT(r.prepeak_breaks_central_fraction, 0.5);
  EXPECT_TRUE(r.centre_split);
}

// With the seed paper's R_T = R_n a small disc crushes under its flats: few of the breaks
// before the peak lie in the middle, and the result says its sigma_t is not a tensile
// strength (a calibration leaves such discs out).
TEST(Lab, BrazilianDiscCrushingUnderItsFlatsIsFlagged) {
  const auto config = ts::lab_config(
      kMaterial +
          "specimen: {shape: disc, diameter: 12 mm, height: 6 mm, radius: 0.6 mm, seed: 1}\n"
          "loading: {strain_rate: 10, max_strain: 0.1}\n"
          "output: {snapshot: false, plot: false}\n",
      LabTest::kBrazilian);
  const auto r = calibrate::run_brazilian(config);
  EXPECT_LT(r.prepeak_breaks_central_fraction, calibrate::kCentreSplitShare);
  EXPECT_FALSE(r.centre_split);
  EXPECT_NE(calibrate::summarize(r).find("did not split from its centre"), std::string::npos);
}

// The flattened disc's factor (Wang et al. 2004): the point-load formula without flats, and
// below it by 4 % at the default 20 degrees, falling with the flats' width.
TEST(Lab, FlattenedDiscFactor) {
  EXPECT_EQ(calibrate::flat_disc_factor(0.0), 1.0);
  EXPECT_NEAR(calibrate::flat_disc_factor(1e-4), 1.0, 1e-8);
  const double deg = M_PI / 180.0;
  // By hand at alpha = 10 degrees: (3.889964^2 / 15.83791) x 1.005095.
  EXPECT_NEAR(calibrate::flat_disc_factor(20 * deg), 0.960286, 2e-6);
  double previous = 1.0;
  for (int a = 5; a <= 60; a += 5) {
    const double k = calibrate::flat_disc_factor(a * deg);
    EXPECT_LT(k, previous) << a;
    previous = k;
  }
}

TEST(Lab, UnstableTimeStepInAPackingIsDetected) {
  auto config = small_ucs("");
  config.kernel.time_step_safety = 1.9;
  config.kernel.local_damping = 0.0;
  try {
    calibrate::run_ucs(config);
    FAIL() << "dt = 1.9 dt_cr must be caught";
  } catch (const kernel::InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the critical step"), std::string::npos)
        << e.what();
  }
}

// A lab config may take its rock from a calibrated PARAMS.yaml: the material, the specimen's
// radius, bond gap and slit fraction, the damping, and the calibration's dimensionless rate,
// which gives back the calibration's own strain rates at its own specimen sizes.
TEST(Lab, ParamsFileSuppliesTheCalibratedRock) {
  const std::string params = std::string(ROCKDEM_SOURCE_DIR) + "/data/params/sandstone.yaml";
  const std::string specimen = "specimen: {shape: cylinder, diameter: 50 mm, height: 100 mm}\n";
  const auto ucs = ts::lab_config("params: " + params + "\n" + specimen, LabTest::kUcs);
  const auto file = io::ConfigNode::load_file(params);
  EXPECT_EQ(ucs.params_file, params);
  EXPECT_EQ(ucs.material.k_n, calibrate::read_material(file.section("material")).k_n);
  EXPECT_EQ(ucs.material.rolling_friction, 0.0);
  EXPECT_NEAR(ucs.specimen.radius, 0.0017857142857142859, 1e-15);
  EXPECT_EQ(ucs.specimen.bond_gap, file.section("specimen").number("bond_gap", {}));
  EXPECT_EQ(ucs.specimen.slit_fraction, 0.0);
  EXPECT_EQ(ucs.loading.approach_factor, 4.0);
  // The file's loading control, unless the config names one.
  EXPECT_EQ(ucs.loading.control, calibrate::LoadingControl::kRamp);
  EXPECT_EQ(
      ts::lab_config("params: " + params + "\n" + specimen + "loading: {control: output_samples}\n",
                     LabTest::kUcs)
          .loading.control,
      calibrate::LoadingControl::kOutputSamples);
  const auto rate = [&](const char* key) {
    return file.section("loading").quantity(key, io::dim::kRate, io::Range::positive());
  };
  EXPECT_NEAR(ucs.loading.strain_rate, rate("ucs_strain_rate"), 1e-9 * rate("ucs_strain_rate"));
  const auto disc = ts::lab_config(
      "params: " + params + "\nspecimen: {shape: disc, diameter: 50 mm, height: 25 mm}\n",
      LabTest::kBrazilian);
  EXPECT_NEAR(disc.loading.strain_rate, rate("brazilian_strain_rate"),
              1e-9 * rate("brazilian_strain_rate"));
  // The config's own keys win.
  const auto own = ts::lab_config("params: " + params +
                                      "\nspecimen: {shape: cylinder, diameter: 50 mm, height: "
                                      "100 mm, radius: 2 mm}\nloading: {strain_rate: 1}\n",
                                  LabTest::kUcs);
  EXPECT_EQ(own.specimen.radius, 2e-3);
  EXPECT_EQ(own.loading.strain_rate, 1.0);
  // Another radius keeps the calibrated rock: Huang's scaling, k ~ r, R ~ r^2.
  const auto calibrated = calibrate::read_material(file.section("material"));
  const double s = 2e-3 / ucs.specimen.radius;
  EXPECT_NEAR(own.material.k_n, calibrated.k_n * s, 1e-12 * calibrated.k_n);
  EXPECT_NEAR(own.material.k_T, calibrated.k_T * s, 1e-12 * calibrated.k_T);
  EXPECT_NEAR(own.material.R_n, calibrated.R_n * s * s, 1e-12 * calibrated.R_n);
  EXPECT_NEAR(own.material.R_T, calibrated.R_T * s * s, 1e-12 * calibrated.R_T);
  EXPECT_EQ(own.material.density, calibrated.density);
  // ... and the calibration's dimensionless rate, which Huang's scaling leaves unchanged.
  const auto rescaled = ts::lab_config("params: " + params +
                                           "\nspecimen: {shape: cylinder, diameter: 50 mm, "
                                           "height: 100 mm, radius: 2 mm}\n",
                                       LabTest::kUcs);
  EXPECT_NEAR(rescaled.loading.strain_rate, ucs.loading.strain_rate,
              1e-9 * ucs.loading.strain_rate);
  EXPECT_THROW(ts::lab_config("params: " + params + "\n" + kMaterial + specimen, LabTest::kUcs),
               io::InputError);
  EXPECT_THROW(ts::lab_config("params: nowhere.yaml\n" + specimen, LabTest::kUcs), io::InputError);
}
