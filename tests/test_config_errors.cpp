// Command-line and --set errors; the file corpus is in test_bad_inputs.cpp.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/config_node.hpp"
#include "test_helpers.hpp"

using namespace rockdem;

namespace {

const char* kGood =
    R"(material: {k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 86 N, friction: 0.5, density: 2500 kg/m^3}
specimen: {packing: random, shape: cylinder, diameter: 20 mm, height: 40 mm, radius: 0.7 mm}
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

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

TEST(ConfigErrors, ARepeatedSetKeyTakesTheLastValue) {
  // Scripts append their own overrides to a user's (scripts/cutting-trend-ensembles.sh puts
  // DISC_EXTRA after its rock.radius), so the order of repeated keys must decide, not fail.
  auto root = io::ConfigNode::load_text("rock: {radius: 2 mm}\n", "case.yaml");
  root.set("rock.radius", "2.5 mm");
  root.set("rock.radius", "1.6 mm");
  const auto rock = root.section("rock");
  EXPECT_DOUBLE_EQ(rock.quantity("radius", io::dim::kLength, io::Range::positive()), 1.6e-3);
  EXPECT_TRUE(rock.overridden("radius"));
  const auto dir = ts::scratch("config-set-twice");
  ts::write_text(dir / "c.yaml", kGood);
  const auto last_bad = ts::run_rockdem("ucs " + (dir / "c.yaml").string() +
                                        " --set material.k_n=5.4e6 --set material.k_n=-1 -o " +
                                        (dir / "o" / "r.yaml").string());
  EXPECT_EQ(last_bad.exit_code, 2) << last_bad.output;
  EXPECT_NE(last_bad.output.find("'material.k_n' (from --set)"), std::string::npos)
      << last_bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}
