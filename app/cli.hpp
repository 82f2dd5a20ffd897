#pragma once
// Command-line parsing for the rockdem subcommands.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rockdem::app {

struct CommandLine {
  std::string command;  ///< ucs | brazilian | bench | calibrate | verify
  std::string config;   ///< CONFIG.yaml
  std::string output;   ///< -o RESULT.yaml
  std::vector<std::pair<std::string, std::string>> sets;  ///< --set key=value
  std::optional<long> seed;                               ///< --seed N
  int threads = 0;                                        ///< --threads N (0: OpenMP default)
  int seeds = 0;                                          ///< --seeds N (verify; 0: the file's)
  /// verify --first-seed S: the packings are S .. S+N-1 (-1: 1001 with --seeds, else the file's).
  long first_seed = -1;
  double rate = 0;              ///< verify --rate R: dimensionless loading rate [-] (0: the file's)
  std::string bench_sizes;      ///< bench --sizes N,N,... (particle counts)
  std::string bench_threads;    ///< bench --threads N,N,...
  long bench_steps = 0;         ///< bench --steps N (0: the default)
  bool bench_shuffled = false;  ///< bench --shuffled: also time a shuffled particle order
  bool bench_morton = false;    ///< bench --morton: also time spheres in Morton (Z-curve) order
  bool bench_skips = false;     ///< bench --skips: also time without the skipped rebuilds
  bool bench_sse2 = false;      ///< bench --sse2: also time the bond groups in SSE2, not AVX
  /// bench CONFIG --scalar-contacts: also run the test with the contacts one at a time.
  bool bench_scalar_contacts = false;
  std::string restart;  ///< cut --restart CHECKPOINT.h5
  bool help = false;
  std::string joined;  ///< the whole command line, for provenance
};

/// Throws io::InputError on a malformed command line.
CommandLine parse_command_line(int argc, char** argv);

std::string usage(const std::string& command);

}  // namespace rockdem::app
