// Nothing lost: a cutting run continued from its HDF5 checkpoint ends exactly as a run that
// was never interrupted, also after kill -9; a checkpoint of other inputs or a damaged one is
// refused with exit code 2.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "cutting/cut_run.hpp"
#include "io/checkpoint_file.hpp"
#include "io/config_node.hpp"
#include "test_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rockdem;

// Two short passes of a pick across a small block: a checkpoint every 4 of 40 force samples,
// so checkpoints fall inside either pass.
const char* kCase = R"(rock:
  material: {k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 86 N, friction: 0.5, density: 2500 kg/m^3}
  calibrated_radius: 0.7 mm
  radius: 2.5 mm
block: {length: 60 mm, width: 70 mm, height: 30 mm, seed: 3, fixed_layer: 1}
tool: {type: pick, cone_angle: 80 deg, tip_radius: 1 mm, insert_diameter: 16 mm, friction: 0.3}
motion: {type: linear, depth: 5 mm, speed: 4 m/s, attack_angle: 50 deg, travel: 25 mm, passes: 2, spacing: 16 mm}
output: {samples: 40, snapshots: 0, plot: false, checkpoint_samples: 4}
)";

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expect_same(const cutting::CutResult& a, const cutting::CutResult& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    SCOPED_TRACE("sample " + std::to_string(k));
    EXPECT_EQ(a.samples[k].time, b.samples[k].time);
    EXPECT_EQ(a.samples[k].mean, b.samples[k].mean);
    EXPECT_EQ(a.samples[k].max, b.samples[k].max);
    EXPECT_EQ(a.samples[k].moment, b.samples[k].moment);
    EXPECT_EQ(a.samples[k].broken, b.samples[k].broken);
  }
  ASSERT_EQ(a.passes.size(), b.passes.size());
  for (std::size_t k = 0; k < a.passes.size(); ++k) {
    EXPECT_EQ(a.passes[k].steady.mean, b.passes[k].steady.mean);
    EXPECT_EQ(a.passes[k].steady.std, b.passes[k].steady.std);
    EXPECT_EQ(a.passes[k].work, b.passes[k].work);
    EXPECT_EQ(a.passes[k].detached_volume, b.passes[k].detached_volume);
  }
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_GT(a.deepest_tool_overlap, 0.0) << "the tool touched the rock";
  EXPECT_EQ(a.deepest_tool_overlap, b.deepest_tool_overlap) << "kept across the restart";
  EXPECT_EQ(a.tensile, b.tensile);
  EXPECT_EQ(a.shear, b.shear);
  EXPECT_EQ(a.chips.chips.size(), b.chips.chips.size());
  EXPECT_EQ(a.energy.kinetic, b.energy.kinetic);
  EXPECT_EQ(a.energy.damping, b.energy.damping);
  EXPECT_EQ(a.energy.boundary_work, b.energy.boundary_work);
  EXPECT_EQ(a.energy.boundary_elastic, b.energy.boundary_elastic);
}

cutting::CutConfig case_config(const fs::path& file, bool absorbing = false,
                               const std::string& extra = "") {
  std::string text = kCase + extra;
  if (absorbing) {
    text.replace(text.find("fixed_layer: 1}"), 15, "fixed_layer: 1, boundary: absorbing}");
    text.replace(text.find("  radius: 2.5 mm\n"), 16, "  radius: 2.5 mm\n  E: 10 GPa\n  nu: 0.2\n");
  }
  ts::write_text(file, text);
  return cutting::read_cut_config(io::ConfigNode::load_file(file.string()));
}

}  // namespace

class RestartBoundary : public ::testing::TestWithParam<bool> {};

// Held layers, and absorbing ones: their anchors are rebuilt with the scene, and the dashpots'
// work is part of the saved damping.
TEST_P(RestartBoundary, CutContinuedFromItsCheckpointMatchesTheUninterruptedRun) {
  const auto dir = ts::scratch(GetParam() ? "restart-inprocess-absorbing" : "restart-inprocess");
  const auto config = case_config(dir / "case.yaml", GetParam());
  ASSERT_EQ(config.block.boundary,
            GetParam() ? cutting::BlockBoundary::kAbsorbing : cutting::BlockBoundary::kHeld);
  cutting::CutRunFiles files;
  files.checkpoint = (dir / "checkpoint.h5").string();
  files.input_hash = "same";
  const auto whole = cutting::run_cut(config, files);
  EXPECT_GE(whole.checkpoints, 5);  // every 4 samples
  ASSERT_TRUE(fs::exists(files.checkpoint));
  files.restart = files.checkpoint;  // the last one: late in the second pass
  files.checkpoint = (dir / "again.h5").string();
  const auto continued = cutting::run_cut(config, files);
  EXPECT_TRUE(continued.restarted);
  expect_same(whole, continued);

  files.input_hash = "other";
  EXPECT_THROW(cutting::check_restart(config, files), io::InputError);
}

// A flat-jointed rock: the interfaces' frames, rotations, element shears and breaks are part
// of the checkpoint.
TEST(Restart, FlatJointedCutContinuesBitForBit) {
  const auto dir = ts::scratch("restart-flat-joint");
  std::string text = kCase;
  const std::string before = "friction: 0.5, density";
  text.replace(text.find(before), before.size(), "friction: 0.5, flat_joint_elements: 4, density");
  // Stronger under the tool than the point-bonded rock: a stiffer tool keeps the spheres out.
  const std::string tool = "friction: 0.3}";
  text.replace(text.find(tool), tool.size(), "friction: 0.3, stiffness_ratio: 10}");
  ts::write_text(dir / "case.yaml", text);
  const auto config =
      cutting::read_cut_config(io::ConfigNode::load_file((dir / "case.yaml").string()));
  ASSERT_EQ(config.rock.material.flat_joint_elements, 4);
  cutting::CutRunFiles files;
  files.checkpoint = (dir / "checkpoint.h5").string();
  files.input_hash = "same";
  const auto whole = cutting::run_cut(config, files);
  ASSERT_TRUE(fs::exists(files.checkpoint));
  files.restart = files.checkpoint;
  files.checkpoint = (dir / "again.h5").string();
  const auto continued = cutting::run_cut(config, files);
  EXPECT_TRUE(continued.restarted);
  expect_same(whole, continued);
}

INSTANTIATE_TEST_SUITE_P(Layers, RestartBoundary, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "absorbing" : "held"; });

namespace {

// The same steps alone do not show the interval's place was restored: where the ratio has not
// changed since the last estimate, a restore that lost it re-estimates the same ratio. The
// schedule does show it. Estimates run at builds 1, 1 + k, 1 + 2k, ...; a restore inside an
// interval that lost the reused ratio or the builds since the estimate would start a new one.
void expect_schedule_kept(const std::string& checkpoint, int k, const cutting::CutResult& whole,
                          const cutting::CutResult& continued) {
  long builds = 0, since = -1;
  rockdem::io::read_checkpoint(checkpoint, [&](kernel::StateVisitor& v) {
    v.group("simulation", [&] {
      v.value("rebuilds", builds);
      v.value("builds_since_spectral", since);
    });
  });
  ASSERT_EQ(since, (builds - 1) % k) << "the saved schedule: estimates at builds 1 + m k";
  // Inside an interval and not at its last build, so that the next build is not an estimate
  // of the right schedule anyway.
  ASSERT_GE(since, 1) << "move the checkpoint: it falls at an estimate";
  ASSERT_LE(since, k - 2) << "move the checkpoint: the next build estimates anyway";
  ASSERT_GE(continued.spectral.estimates, 1) << "no estimate after the restore to test";
  EXPECT_EQ(continued.spectral.last_build, whole.spectral.last_build);
  const long first_after = builds + (k - since);
  EXPECT_EQ(continued.spectral.estimates, (whole.spectral.last_build - first_after) / k + 1);
}

}  // namespace

// The spectral step is a function of the state at each neighbour build and nothing else, so a
// restored run steps exactly as the uninterrupted one; with a longer interval the reused ratio
// and the builds since the estimate are part of the state (checkpoints fall inside intervals).
class RestartSpectral : public ::testing::TestWithParam<int> {};

TEST_P(RestartSpectral, TimeStepContinuesBitForBit) {
  const int interval = GetParam();
  const auto dir = ts::scratch("restart-spectral-" + std::to_string(interval));
  const auto config = case_config(
      dir / "case.yaml", false,
      "time_step: {estimate: spectral, spectral_interval: " + std::to_string(interval) + "}\n");
  ASSERT_EQ(config.rock.time_step_estimate, kernel::TimeStepEstimate::kSpectral);
  ASSERT_EQ(config.rock.spectral_interval, interval);
  cutting::CutRunFiles files;
  files.checkpoint = (dir / "checkpoint.h5").string();
  files.input_hash = "same";
  const auto whole = cutting::run_cut(config, files);
  // A ratio that never changed would give the same steps whether or not it was restored.
  ASSERT_LT(whole.spectral.ratio_min, whole.spectral.ratio_max);
  files.restart = files.checkpoint;
  files.checkpoint = (dir / "again.h5").string();
  const auto continued = cutting::run_cut(config, files);
  EXPECT_TRUE(continued.restarted);
  EXPECT_LT(continued.spectral.estimates, whole.spectral.estimates) << "counted from the restore";
  expect_same(whole, continued);
  if (interval > 1) expect_schedule_kept(files.restart, interval, whole, continued);
}

INSTANTIATE_TEST_SUITE_P(Interval, RestartSpectral, ::testing::Values(1, 9));

TEST(Restart, CutKilledWithSigkillAndRestartedWritesTheSameForces) {
  const auto dir = ts::scratch("restart-kill");
  ts::write_text(dir / "case.yaml", kCase);
  const std::string config = (dir / "case.yaml").string();
  const auto whole = ts::run_rockdem("cut " + config + " -o " + (dir / "a" / "r.yaml").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_FALSE(fs::exists(dir / "a" / "r_checkpoint.h5")) << "a finished run removes it";

  // Start the same run, kill it hard right after its first checkpoint, then restart it.
  const std::string out = (dir / "b" / "r.yaml").string();
  const fs::path checkpoint = dir / "b" / "r_checkpoint.h5";
  const pid_t pid = ts::spawn_rockdem({"cut", config, "-o", out});
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (!fs::exists(checkpoint) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  ASSERT_TRUE(fs::exists(checkpoint));
  EXPECT_FALSE(fs::exists(out)) << "a killed run leaves no result";

  const auto resumed =
      ts::run_rockdem("cut " + config + " -o " + out + " --restart " + checkpoint.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_bytes(dir / "a" / "r_forces.csv"), read_bytes(dir / "b" / "r_forces.csv"));
  EXPECT_EQ(read_bytes(dir / "a" / "r_chips.csv"), read_bytes(dir / "b" / "r_chips.csv"));
}

TEST(Restart, DamagedOrForeignCheckpointsExitTwoAndWriteNothing) {
  const auto dir = ts::scratch("restart-bad");
  ts::write_text(dir / "case.yaml", kCase);
  const std::string config = (dir / "case.yaml").string();
  // A real checkpoint: in-process, for the same inputs the command line computes.
  auto c = case_config(dir / "case.yaml");
  c.motion.tracks.resize(1);
  cutting::CutRunFiles files;
  files.checkpoint = (dir / "real.h5").string();
  c.output.checkpoint_samples = 2;
  cutting::run_cut(c, files);  // the tracks differ, so its hash and passes are foreign
  const std::string real = read_bytes(dir / "real.h5");
  ts::write_text(dir / "truncated.h5", real.substr(0, real.size() / 2));
  ts::write_text(dir / "text.h5", "not a checkpoint\n");
  ts::write_text(dir / "empty.h5", "");
  const struct {
    const char* file;
    const char* fragment;
  } cases[] = {
      {"real.h5", "checkpoint was written for other inputs"},
      {"truncated.h5", "checkpoint"},
      {"text.h5", "not an HDF5 file"},
      {"empty.h5", "not an HDF5 file"},
      {"missing.h5", "no such checkpoint file"},
  };
  for (const auto& k : cases) {
    SCOPED_TRACE(k.file);
    const auto r = ts::run_rockdem("cut " + config + " -o " + (dir / "out" / "r.yaml").string() +
                                   " --restart " + (dir / k.file).string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(k.fragment), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(k.file), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}
