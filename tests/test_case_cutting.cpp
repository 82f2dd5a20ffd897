// Shortened cutting cases against data/reference/cutting_short.yaml (inputs, expected values,
// relative tolerances). After an intended change, rerun with ROCKDEM_REGENERATE=1 and review
// the diff.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "cutting/cut_run.hpp"
#include "io/config_node.hpp"
#include "reference_file.hpp"

using namespace rockdem;

namespace {

const std::string kReference =
    std::string(ROCKDEM_SOURCE_DIR) + "/data/reference/cutting_short.yaml";

double measured(const cutting::CutResult& r, const std::string& key) {
  const auto& f = r.passes.back().steady;
  if (key == "particles") return r.particles;
  if (key == "bonds") return r.bonds;
  if (key == "mean_cutting") return f.mean.x();
  if (key == "mean_normal") return f.mean.y();
  if (key == "broken_bonds") return r.tensile + r.shear;
  if (key == "damage_depth_p95") return r.damage.depth_p95;
  if (key == "deepest_tool_overlap") return r.deepest_tool_overlap;
  ADD_FAILURE() << "unknown reference key " << key;
  return NAN;
}

void check_case(const std::string& name) {
  YAML::Node reference = YAML::LoadFile(kReference);
  YAML::Node entry = reference[name];
  ASSERT_TRUE(entry.IsDefined()) << name << " missing in " << kReference;
  auto root = rockdem::test_support::reference_config(entry);
  const auto config = cutting::read_cut_config(root);
  const auto result = cutting::run_cut(config, {});
  // Whatever the reference says, a cut must push back on the tool, finitely, and break rock.
  const auto& f = result.passes.back().steady;
  ASSERT_TRUE(f.mean.allFinite());
  EXPECT_GT(f.mean.x(), 0.0) << "the rock must resist the tool's motion";
  EXPECT_GT(f.mean.y(), 0.0) << "the rock must push the tool out";
  EXPECT_GT(result.tensile + result.shear, 0);
  EXPECT_GT(result.deepest_tool_overlap, 0.0);
  EXPECT_LT(result.deepest_tool_overlap, config.tool.overlap_limit) << "the run would have stopped";
  EXPECT_LT(std::abs(result.energy.balance_error()), 0.02);
  // The damage zone counts every break and lies inside the block.
  const auto& d = result.damage;
  EXPECT_EQ(d.breaks, result.tensile + result.shear);
  EXPECT_GT(d.lateral_p95, 0.0);
  EXPECT_LE(d.lateral_p95, d.lateral_max);
  EXPECT_GT(d.depth_p95, 0.0);
  EXPECT_LE(d.depth_p95, d.depth_max);
  EXPECT_LT(d.depth_max, config.block.height);
  EXPECT_GT(d.bottom_clearance, 0.0) << "a shallow cut must not break the held bottom's bonds";
  rockdem::test_support::check_against_reference(
      kReference, reference, name, [&](const std::string& key) { return measured(result, key); });
}

}  // namespace

TEST(CaseCutting, ShortLinearPickMatchesReference) { check_case("pick_linear"); }

// A tool 30 times stiffer than the bonds lowers the time step once spheres reach it. The pass
// was counted in steps at the first step's dt; until stop 37 it ran that count at the smaller
// step and stopped short (a tenfold tool travelled 63 % of the pass) while the forces CSV
// reported the whole travel.
TEST(CaseCutting, StiffToolTravelsTheWholePassWhenTheTimeStepFalls) {
  YAML::Node reference = YAML::LoadFile(kReference);
  auto root = rockdem::test_support::reference_config(reference["pick_linear"]);
  root.set("tool.stiffness_ratio", "30");
  const auto config = cutting::read_cut_config(root);
  const auto r = cutting::run_cut(config, {});
  const double pass_travel = r.passes.back().travel;
  const double speed = config.motion.speed;
  ASSERT_FALSE(r.samples.empty());
  const auto& last = r.samples.back();
  // One pass from t = 0 (its first step counted the pass): the mean step over the run.
  const double mean_dt = last.time / static_cast<double>(r.steps);
  EXPECT_LT(r.dt, 0.95 * mean_dt) << "the step no longer falls here; pick a stiffer tool";
  EXPECT_NEAR(last.time * speed, pass_travel, 3 * speed * mean_dt) << "the tool stopped short";
  EXPECT_NEAR(last.travel, pass_travel, 3 * speed * mean_dt) << "the travel column";
}
TEST(CaseCutting, ShortDrumPickMatchesReference) { check_case("pick_drum"); }
TEST(CaseCutting, ShortRollingDiscMatchesReference) { check_case("disc_rolling"); }
