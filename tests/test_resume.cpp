// Nothing lost: `rockdem calibrate` killed with SIGKILL at several points and started again
// with the same command repeats no finished DEM run and writes the same parameter file as a
// run that was never interrupted.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "test_helpers.hpp"

namespace {

namespace fs = std::filesystem;

// A small calibration: 8 particles across, one fitting and one verification packing.
const char* kTarget = R"(rock: resume-test
target: {E: 19825 MPa, nu: 0.21, sigma_c: 34.8 MPa, sigma_t: 6.7 MPa}
density: 2600 kg/m^3
radius: 2 mm
resolution: 8
seeds: [7]
verification_seeds: [1001]
)";

long lines_in(const fs::path& p) {
  std::ifstream in(p);
  long n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty() && line.back() == ';';
  return n;
}

// The parameter file less what differs between invocations: the date, wall times and how many
// tests this invocation simulated or found in the journal.
std::string comparable(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream kept;
  for (std::string line; std::getline(in, line);)
    if (line.find("date:") == std::string::npos && line.find("wall_seconds") == std::string::npos &&
        line.find("simulated_now") == std::string::npos &&
        line.find("read_from_journal") == std::string::npos &&
        line.find("dem_seconds") == std::string::npos &&
        line.find("command:") == std::string::npos &&
        line.find("input_hash") == std::string::npos && line.find(".yaml:") == std::string::npos)
      kept << line << "\n";
  return kept.str();
}

// Runs the calibration until the journal holds `runs` finished runs (0: until it has begun),
// then kills it; returns false if it finished first.
bool run_and_kill(const std::vector<std::string>& args, const fs::path& journal,
                  const fs::path& log, long runs) {
  const pid_t pid = ts::spawn_rockdem(args);
  if (pid <= 0) return false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  while (std::chrono::steady_clock::now() < deadline) {
    if (runs == 0 ? fs::exists(log) : lines_in(journal) >= runs) break;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status);
}

}  // namespace

TEST(Resume, CalibrationKilledAtSeveralPointsEndsWithTheSameParameterFile) {
  const auto dir = ts::scratch("resume-kill");
  ts::write_text(dir / "target.yaml", kTarget);
  const std::string target = (dir / "target.yaml").string();
  fs::create_directories(dir / "a");
  ts::write_text(dir / "a" / "p_log.txt", "a stale line of an earlier calibration\n");
  const auto whole =
      ts::run_rockdem("calibrate " + target + " -o " + (dir / "a" / "p.yaml").string());
  ASSERT_TRUE(whole.exit_code == 0 || whole.exit_code == 3) << whole.output;
  EXPECT_EQ(ts::read_text(dir / "a" / "p_log.txt").find("stale"), std::string::npos)
      << "a calibration from scratch starts a new log";
  const long total = lines_in(dir / "a" / "p.yaml.journal");
  ASSERT_GE(total, 5);

  const fs::path out = dir / "b" / "p.yaml";
  const std::vector<std::string> args{"calibrate", target, "-o", out.string()};
  const fs::path journal = out.string() + ".journal";
  // Before the first run finishes, after two runs, and after all but the last.
  for (long runs : {0L, 2L, total - 1}) {
    SCOPED_TRACE("killed at " + std::to_string(runs) + " runs");
    ASSERT_TRUE(run_and_kill(args, journal, dir / "b" / "p_log.txt", runs));
    EXPECT_FALSE(fs::exists(out)) << "a killed calibration leaves no parameter file";
    EXPECT_GE(lines_in(journal), runs);
  }
  const auto resumed = ts::run_rockdem("calibrate " + target + " -o " + out.string());
  ASSERT_EQ(resumed.exit_code, whole.exit_code) << resumed.output;
  EXPECT_EQ(lines_in(journal), total) << "no finished run may be repeated";
  // Restarted twice with finished runs in the journal (and once more now): each resumption
  // wrote a "resuming" line, and appending keeps the earlier ones.
  const std::string log = ts::read_text(dir / "b" / "p_log.txt");
  std::size_t resumptions = 0;
  for (auto at = log.find("resuming"); at != std::string::npos; at = log.find("resuming", at + 1))
    ++resumptions;
  EXPECT_GE(resumptions, 2u) << "a resumed calibration appends to the log it continues";
  EXPECT_EQ(comparable(dir / "a" / "p.yaml"), comparable(out));

  // The journal keeps results, not curves: a copy of it in a fresh folder gives the same file,
  // and a report that says which curves it could not link, where the first run linked them.
  fs::create_directories(dir / "c");
  fs::copy_file(dir / "a" / "p.yaml.journal", dir / "c" / "p.yaml.journal");
  const auto copied =
      ts::run_rockdem("calibrate " + target + " -o " + (dir / "c" / "p.yaml").string());
  ASSERT_EQ(copied.exit_code, whole.exit_code) << copied.output;
  EXPECT_EQ(comparable(dir / "a" / "p.yaml"), comparable(dir / "c" / "p.yaml"));
  const std::string first = ts::read_text(dir / "a" / "p_report.md");
  const std::string again = ts::read_text(dir / "c" / "p_report.md");
  EXPECT_NE(first.find("_ucs_curve.png)"), std::string::npos) << first;
  EXPECT_EQ(first.find("no curve"), std::string::npos) << first;
  EXPECT_NE(again.find("(UCS: no curve)"), std::string::npos) << again;
  EXPECT_NE(again.find("curves are missing"), std::string::npos) << again;
}
