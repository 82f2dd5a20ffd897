// Shortened variants of cases/ against reference files in data/reference/ (LAMMPS-style:
// inputs, expected values and tolerances in one YAML file). After an intended change, rerun
// with ROCKDEM_REGENERATE=1 to rewrite the expected values, and review the diff.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "calibrate/lab_brazilian.hpp"
#include "calibrate/lab_ucs.hpp"
#include "io/config_node.hpp"

using namespace rockdem;

namespace {

const std::string kReference =
    std::string(ROCKDEM_SOURCE_DIR) + "/data/reference/sandstone_short.yaml";

double measured(const calibrate::LabResult& r, const std::string& key) {
  if (key == "E") return r.E;
  if (key == "nu") return r.nu;
  if (key == "sigma_c") return r.sigma_c;
  if (key == "sigma_t") return r.sigma_t;
  if (key == "particles") return r.particles;
  if (key == "bonds") return r.bonds;
  ADD_FAILURE() << "unknown reference key " << key;
  return NAN;
}

void check_case(const std::string& name, calibrate::LabTest test) {
  YAML::Node reference = YAML::LoadFile(kReference);
  YAML::Node entry = reference[name];
  ASSERT_TRUE(entry.IsDefined()) << name << " missing in " << kReference;
  auto root = io::ConfigNode::load_file(std::string(ROCKDEM_SOURCE_DIR) + "/" +
                                        entry["config"].as<std::string>());
  for (const auto& o : entry["overrides"])
    root.set(o.first.as<std::string>(), o.second.as<std::string>());
  const auto config = calibrate::read_lab_config(root, test);
  const auto result = test == calibrate::LabTest::kUcs ? calibrate::run_ucs(config)
                                                       : calibrate::run_brazilian(config);
  const bool regenerate = std::getenv("ROCKDEM_REGENERATE") != nullptr;
  for (const auto& t : entry["tolerance"]) {
    const std::string key = t.first.as<std::string>();
    const double value = measured(result, key);
    if (regenerate) {
      entry["expected"][key] = value;
      continue;
    }
    const double expected = entry["expected"][key].as<double>();
    const double tolerance = t.second.as<double>();  // relative
    EXPECT_NEAR(value, expected, tolerance * std::abs(expected)) << name << "." << key;
  }
  if (regenerate) {  // keep the file's leading comment, rewrite the rest
    std::ifstream in(kReference);
    std::string header, line;
    while (std::getline(in, line) && line.rfind("#", 0) == 0) header += line + "\n";
    in.close();
    std::ofstream(kReference) << header << reference << "\n";
  }
}

}  // namespace

TEST(CaseSandstone, ShortUcsMatchesReference) { check_case("ucs", calibrate::LabTest::kUcs); }

TEST(CaseSandstone, ShortBrazilianMatchesReference) {
  check_case("brazilian", calibrate::LabTest::kBrazilian);
}
