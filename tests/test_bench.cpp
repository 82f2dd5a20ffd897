// `rockdem bench` (the kernel benchmark) as a command: no timing is asserted, only that it
// records every run and that the kernel is deterministic across thread counts.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "test_helpers.hpp"

// The kernel benchmark's own output: every run recorded, the same final state on 1 and 2
// threads (its checksum), and no warning.
TEST(Bench, KernelBenchIsDeterministicAcrossThreads) {
  const auto dir = ts::scratch("kernel-bench");
  const auto out = dir / "bench.yaml";
  const auto r = ts::run_rockdem("bench --sizes 600 --threads 1,2 --steps 50 --skips --morton -o " +
                                 out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("WARNING"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 threads over 1: kernel"), std::string::npos) << r.output;
  const YAML::Node runs = YAML::LoadFile(out.string())["kernel_bench"];
  ASSERT_EQ(runs.size(), 5u);  // spatial on 1, 2 threads; morton on 1, 2; rebuild every step
  EXPECT_EQ(runs[0]["checksum"].as<double>(), runs[1]["checksum"].as<double>());
  EXPECT_EQ(runs[2]["order"].as<std::string>(), "morton");
  EXPECT_EQ(runs[2]["checksum"].as<double>(), runs[3]["checksum"].as<double>());
  EXPECT_EQ(runs[0]["checksum"].as<double>(), runs[4]["checksum"].as<double>());
  for (const auto& run : runs) {
    EXPECT_GT(run["particle_steps_per_second"].as<double>(), 0.0);
    EXPECT_GT(run["bytes_per_particle"].as<double>(), 500.0);
    EXPECT_GT(run["bonds"].as<long>(), run["particles"].as<long>());
    EXPECT_GT(run["compute_probe_sqrt_per_second"].as<double>(), 1e6);
    // Every pass the scene runs shows its time (the integrate pass read 0 for a while).
    for (const char* pass : {"bonds", "gather", "walls", "integrate"})
      EXPECT_GT(run["pass_ns_per_particle_step"][pass].as<double>(), 0.0) << pass;
  }
}
