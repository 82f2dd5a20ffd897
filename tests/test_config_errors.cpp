// Bad input ends with exit code 2, one message naming the file and key, and no output.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_helpers.hpp"

using namespace rockdem;

namespace {

const char* kGood =
    R"(material: {k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 86 N, friction: 0.5, density: 2500 kg/m^3}
specimen: {packing: random, shape: cylinder, diameter: 20 mm, height: 40 mm, radius: 0.7 mm}
)";

struct BadCase {
  std::string name;
  std::string yaml;
  std::string fragment;  ///< must appear in the message
};

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(ConfigErrors, EachBadInputExitsTwoAndWritesNothing) {
  const std::string g = kGood;
  const std::vector<BadCase> cases = {
      {"unknown_key", replace(g, "k_T:", "kT:"), "did you mean 'k_T'"},
      {"unknown_section", g + "loadng: {strain_rate: 1}\n", "did you mean 'loading'"},
      {"missing_key", replace(g, "R_n: 86 N, ", ""), "'material.R_n': is missing"},
      {"missing_section", "specimen: {radius: 1 mm}\n", "'material'"},
      {"wrong_unit", replace(g, "86 N,", "86 mm,"), "is a length (m), expected a force (N)"},
      {"not_a_number", replace(g, "friction: 0.5", "friction: lots"), "'lots' is not a number"},
      {"nan", replace(g, "friction: 0.5", "friction: .nan"), "not a finite number"},
      {"negative_stiffness", replace(g, "5.4e6 N/m", "-5.4e6 N/m"),
       "outside the allowed range (0, inf)"},
      {"zero_density", replace(g, "2500 kg/m^3", "0 kg/m^3"), "'material.density'"},
      {"radius_too_large", replace(g, "radius: 0.7 mm", "radius: 5 mm"), "fewer than 4 particles"},
      {"too_many_particles", replace(g, "radius: 0.7 mm", "radius: 1 um"),
       "more than this machine's memory"},
      {"bad_shape", replace(g, "shape: cylinder", "shape: sphere"),
       "not one of cylinder | disc | prism | box"},
      {"missing_packing_file", replace(g, "packing: random", "packing: file, file: nowhere.txt"),
       "not found"},
      {"malformed_yaml", "material: {k_n: [1, \n", "malformed YAML"},
      {"empty", "", "the file is empty"},
      {"not_a_mapping", "- 1\n- 2\n", "must be a mapping"},
  };
  const auto dir = ts::scratch("config-errors");
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto config = dir / (c.name + ".yaml");
    const auto output = dir / (c.name + "_out") / "result.yaml";
    ts::write_text(config, c.yaml);
    const auto r = ts::run_rockdem("ucs " + config.string() + " -o " + output.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.fragment), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(config.string()), std::string::npos) << "message must name the file";
    EXPECT_FALSE(std::filesystem::exists(output.parent_path())) << "nothing may be written";
  }
}

TEST(ConfigErrors, MalformedPackingFileNamesFileAndLine) {
  const auto dir = ts::scratch("config-pack");
  ts::write_text(dir / "pack.txt", "0 0 0 0.001\n0.002 0 zero 0.001\n");
  ts::write_text(dir / "c.yaml",
                 replace(kGood, "packing: random", "packing: file, file: pack.txt"));
  const auto r = ts::run_rockdem("ucs " + (dir / "c.yaml").string() + " -o " +
                                 (dir / "out" / "r.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("pack.txt: line 2"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(ConfigErrors, CommandLineErrors) {
  EXPECT_EQ(ts::run_rockdem("frobnicate x.yaml").exit_code, 2);
  EXPECT_EQ(ts::run_rockdem("ucs").exit_code, 2);
  EXPECT_EQ(ts::run_rockdem("ucs x.yaml --threads zero").exit_code, 2);
  const auto help = ts::run_rockdem("ucs --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("usage: rockdem ucs CONFIG.yaml"), std::string::npos);
  EXPECT_EQ(ts::run_rockdem("brazilian --help").exit_code, 0);
  const auto missing = ts::run_rockdem("ucs /nonexistent/c.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("/nonexistent/c.yaml: no such file"), std::string::npos);
}

TEST(ConfigErrors, SetOverridesAreValidatedToo) {
  const auto dir = ts::scratch("config-set");
  ts::write_text(dir / "c.yaml", kGood);
  const auto r =
      ts::run_rockdem("ucs " + (dir / "c.yaml").string() + " --set loading.strain_rat=2 -o " +
                      (dir / "o" / "r.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("did you mean 'strain_rate'"), std::string::npos) << r.output;
  const auto bad = ts::run_rockdem("ucs " + (dir / "c.yaml").string() +
                                   " --set material.k_n=-1 -o " + (dir / "o" / "r.yaml").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("'material.k_n' (from --set)"), std::string::npos) << bad.output;
  const auto malformed =
      ts::run_rockdem("ucs " + (dir / "c.yaml").string() + " --set 'specimen.radius=[1,' -o " +
                      (dir / "o" / "r.yaml").string());
  EXPECT_EQ(malformed.exit_code, 2) << malformed.output;
  EXPECT_NE(malformed.output.find("malformed value"), std::string::npos) << malformed.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}
