// Balanced batches of independent DEM runs: whole rounds one run per thread, the leftover
// runs on every thread, the same results whatever the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "calibrate/balanced_runs.hpp"
#include "calibrate/calibration.hpp"
#include "calibrate/journal.hpp"
#include "test_helpers.hpp"

using namespace rockdem::calibrate;

namespace {

// Sets the OpenMP thread count for one test and restores it afterwards.
class ThreadCount {
 public:
  explicit ThreadCount(int n) : saved_(omp_get_max_threads()) { omp_set_num_threads(n); }
  ~ThreadCount() { omp_set_num_threads(saved_); }

 private:
  int saved_;
};

int team_size_seen_by_a_run() {
  int team = 0;
#pragma omp parallel
#pragma omp single
  team = omp_get_num_threads();
  return team;
}

}  // namespace

TEST(BalancedRuns, LeftoverRunsGetEveryThread) {
  const ThreadCount two(2);
  std::vector<int> team(5, 0);
  run_balanced(team.size(), [&](std::size_t i) { team[i] = team_size_seen_by_a_run(); });
  // Two whole rounds of one run per thread, then the fifth run alone on both threads.
  EXPECT_EQ(team, (std::vector<int>{1, 1, 1, 1, 2}));
}

TEST(BalancedRuns, AFailedRunIsRethrownOnceTheOthersHaveFinished) {
  const ThreadCount two(2);
  std::atomic<int> finished{0};
  const auto job = [&](std::size_t i) {
    if (i == 0) throw std::runtime_error("run 0 failed");
    ++finished;
  };
  EXPECT_THROW(run_balanced(3, job), std::runtime_error);
  EXPECT_EQ(finished.load(), 2);
}

TEST(BalancedRuns, VerificationIsTheSameOnOneAndTwoThreads) {
  CalibrationSetup s;
  s.radius = 1e-3;
  s.resolution = 8;
  s.density = 2500;
  s.dimensionless_rate = 4e-3;
  const MicroParameters m{5e7, 0.3 * 5e7, 100.0, 2.0 * 100.0, 0.5};
  const std::vector<std::uint64_t> seeds{7};  // on two threads: a leftover run, on both
  const auto run_on = [&](int threads) {
    const ThreadCount count(threads);
    Journal journal((ts::scratch("balanced-" + std::to_string(threads)) / "j").string());
    return verify(s, m, seeds, journal, nullptr, nullptr, {});
  };
  // ~900 spheres and ~3,000 bonds: the bond pass, 80 % of the work, runs split in two.
  const Achieved one = run_on(1), two = run_on(2);
  EXPECT_EQ(one.E.values, two.E.values);
  EXPECT_EQ(one.nu.values, two.nu.values);
  EXPECT_EQ(one.sigma_c.values, two.sigma_c.values);
  EXPECT_EQ(one.sigma_t.values, two.sigma_t.values);
  EXPECT_EQ(one.sigma_t.values.size(), seeds.size());
}
