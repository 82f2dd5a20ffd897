// "Checking fitted macro properties in CI": every parameter file shipped in data/params is
// verified again with the current code. The CI variant is faithful but smaller: the same
// specimens, resolution, rate and micro-parameters, on the first of the file's verification
// packings only (the full check, `rockdem verify FILE`, runs all of them), with a file's
// elastic packings for E and ν (docs/calibration.md, "Elastic packings"); the properties that
// packing gives must match the per-packing values stored in the file, which `rockdem
// calibrate` measured, within 0.5 % (ν: 0.002).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "calibrate/params_file.hpp"
#include "test_helpers.hpp"

namespace fs = std::filesystem;

namespace {

// One test per file, so that ctest -j runs them side by side.
std::vector<std::string> shipped_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(ROCKDEM_SOURCE_DIR) / "data" / "params"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().stem().string());
  std::sort(files.begin(), files.end());
  return files;
}

class ShippedParams : public testing::TestWithParam<std::string> {};

}  // namespace

TEST(ShippedParamsFolder, HoldsAtLeastTheSandstone) {
  const auto files = shipped_files();
  EXPECT_NE(std::find(files.begin(), files.end(), "sandstone"), files.end());
}

INSTANTIATE_TEST_SUITE_P(Files, ShippedParams, testing::ValuesIn(shipped_files()),
                         [](const auto& info) { return info.param; });

TEST_P(ShippedParams, ReproducesItsVerification) {
  const fs::path folder = fs::path(ROCKDEM_SOURCE_DIR) / "data" / "params";
  {
    const fs::directory_entry entry(folder / (GetParam() + ".yaml"));
    const auto node = rockdem::io::ConfigNode::load_file(entry.path().string());
    const auto params = rockdem::calibrate::read_params(node);
    const auto dir = ts::scratch("shipped-" + entry.path().stem().string());
    const auto report = dir / "report.yaml";
    const auto r = ts::run_rockdem("verify " + entry.path().string() + " --seeds 1 -o " +
                                   report.string() + " --threads 1");
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output;
    // Each rerun test leaves its curve next to the report.
    for (const char* test : {"ucs", "brazilian"})
      EXPECT_TRUE(
          fs::exists(dir / "report_runs" / ("seed1001_" + std::string(test) + "_curve.png")))
          << test;
    const YAML::Node stored = YAML::LoadFile(entry.path().string())["achieved"];
    const YAML::Node rerun_report = YAML::LoadFile(report.string());
    const YAML::Node rerun = rerun_report["achieved"];
    // One rerun packing has no scatter of its own: the noise check takes the file's.
    for (const char* key : {"sigma_c", "sigma_t"}) {
      const double file_scatter =
          std::stod(stored[key]["std"].as<std::string>()) /
          std::stod(YAML::LoadFile(entry.path().string())["target"][key].as<std::string>());
      ASSERT_TRUE(rerun_report["noise"][key]) << entry.path() << " " << key;
      EXPECT_NEAR(rerun_report["noise"][key]["scatter"].as<double>(), file_scatter,
                  1e-6 * file_scatter)
          << entry.path() << " " << key;
    }
    // The report pairs the rerun packing with the file's own value of it.
    const YAML::Node change = rerun_report["change_against_file"];
    ASSERT_TRUE(change) << entry.path();
    EXPECT_EQ(change["pairs"].as<int>(), 1);
    // With elastic packings the file's E and ν are carried over all of them, and a rerun on one
    // packing carries them with that packing's own factor: there the full tests' own values are
    // compared, and the paired change, a constant factor over the elastic packings, is still the
    // first values' ratio.
    const YAML::Node stored_elastic = stored["elastic_packings"];
    for (const char* key : {"E", "nu", "sigma_c", "sigma_t", "sigma_1"}) {
      if (!stored[key]) continue;  // sigma_1: only with a triaxial target
      const std::string k = key;
      const bool carried = stored_elastic && (k == "E" || k == "nu");
      const double expected = carried ? stored_elastic["full_" + k][0].as<double>()
                                      : stored[key]["values"][0].as<double>();
      const double got = carried ? rerun["elastic_packings"]["full_" + k][0].as<double>()
                                 : rerun[key]["values"][0].as<double>();
      const double tolerance = k == "nu" ? 0.002 : 0.005 * std::abs(expected);
      EXPECT_NEAR(got, expected, tolerance) << entry.path() << " " << key;
      if (k == "sigma_1") continue;  // not paired
      const double first = stored[key]["values"][0].as<double>();
      const double rerun_first = rerun[key]["values"][0].as<double>();
      const double paired = k == "nu" ? rerun_first - first : rerun_first / first - 1.0;
      EXPECT_NEAR(change[key]["mean"].as<double>(), paired, 1e-8) << entry.path() << " " << key;
    }
    // The status the file claims agrees with its own numbers.
    auto stat = [&](const char* key) {
      auto v = stored[key]["values"].as<std::vector<double>>();
      if (std::string(key) != "nu")
        for (double& x : v) x *= 1e6;  // stored in MPa
      return rockdem::calibrate::statistic_of(v);
    };
    const rockdem::calibrate::Statistic confined =
        stored["sigma_1"] ? stat("sigma_1") : rockdem::calibrate::Statistic{};
    const bool within = rockdem::calibrate::within_tolerance(
        params.target, {stat("E"), stat("nu"), stat("sigma_c"), stat("sigma_t"), confined, {}});
    EXPECT_EQ(within, params.status == "calibrated") << entry.path() << " " << params.status;
  }
}
