#include "app/cli.hpp"

#include <cstdio>
#include <cstdlib>

#include "calibrate/lab_config.hpp"
#include "calibrate/target.hpp"
#include "io/errors.hpp"

namespace rockdem::app {
namespace {

long parse_long(const std::string& flag, const std::string& text, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo || v > hi)
    throw io::InputError("command line: " + flag + " '" + text + "' must be an integer in [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

double parse_double(const std::string& flag, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v >= lo && v <= hi)) {
    char range[64];
    std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
    throw io::InputError("command line: " + flag + " '" + text + "' must be a number in " + range);
  }
  return v;
}

}  // namespace

std::string usage(const std::string& command) {
  const std::string common =
      "  -o RESULT.yaml     result file (default results/<config>_<test>.yaml); curves, plots and\n"
      "                     particle snapshots are written next to it\n"
      "  --set key=value    override a config key, e.g. --set loading.strain_rate=0.25;\n"
      "                     a key set twice takes the last value\n"
      "  --seed N           packing seed (same as --set specimen.seed=N)\n"
      "  --threads N        OpenMP threads (results are identical for any N)\n"
      "  -h, --help         this help\n";
  if (command == "ucs")
    return "usage: rockdem ucs CONFIG.yaml [-o RESULT.yaml] [--set key=value ...] [--seed N] "
           "[--threads N]\n"
           "Virtual unconfined compression test: E, nu, sigma_c and the stress-strain curves.\n" +
           common;
  if (command == "brazilian")
    return "usage: rockdem brazilian CONFIG.yaml [-o RESULT.yaml] [--set key=value ...] [--seed N] "
           "[--threads N]\n"
           "Virtual Brazilian test: sigma_t = 2F/(pi D t) and the force-time curve.\n" +
           common;
  if (command == "triaxial")
    return "usage: rockdem triaxial CONFIG.yaml [-o RESULT.yaml] [--set key=value ...] [--seed N] "
           "[--threads N]\n"
           "Virtual triaxial test: a prism confined by four servo-controlled side walls at\n"
           "loading.confining_stress (sigma_3), loaded axially: sigma_1 at the peak, E, nu and "
           "the\n"
           "deviator stress-strain curves.\n" +
           common;
  if (command == "bench")
    return "usage: rockdem bench [--sizes N,N,..] [--threads N,N,..] [--steps N] [--shuffled]\n"
           "                    [--morton] [--skips] [--sse2] [-o RESULT.yaml]\n"
           "       rockdem bench CONFIG.yaml [--set key=value ...] [--threads N] "
           "[--scalar-contacts]\n"
           "Without a config: times the bonded kernel on elastically loaded sandstone cylinders\n"
           "(default 5,000, 20,000 and 100,000 spheres on 1 and 2 threads, 2,000 steps each):\n"
           "particle-steps and bond-steps per second, time per pass, memory per particle, and\n"
           "the memory bandwidth (STREAM triad); writes results/kernel_bench.yaml.\n"
           "  --shuffled         also time each size with the spheres in random memory order\n"
           "  --morton           also time each size with the spheres in Morton (Z-curve) order\n"
           "  --skips            also time each size rebuilding the neighbour lists every step\n"
           "  --sse2             also time each size with the bond groups in SSE2, not AVX\n"
           "With a config: runs that UCS to post-peak and reports the whole-test time.\n"
           "  --scalar-contacts  then runs it again with the contacts evaluated one at a time\n"
           "                     instead of in SIMD lanes, checks the result is the same and\n"
           "                     prints the time ratio\n" +
           common;
  if (command == "stability")
    return "usage: rockdem stability [-o RESULT.csv]\n"
           "Stability stress test (docs/performance.md): a small bonded cylinder under load with\n"
           "the time step at 0.1-3 x the critical-step estimate (the element bound and the\n"
           "spectral estimate), k_T/k_n 0.01-1, radius ratios 1.5 and 5, with and without local\n"
           "damping; fast platen impacts (1-1000 m/s); and\n"
           "unbonded packings with 1-20 % initial overlaps. Prints and writes (default\n"
           "results/stability.csv) whether each run stayed stable, its energy-balance error and\n"
           "the kernel's message if it stopped the run.\n"
           "  -h, --help         this help\n";
  if (command == "calibrate")
    return "usage: rockdem calibrate TARGET.yaml -o PARAMS.yaml [--threads N]\n"
           "Fits k_n, k_T, R_n, R_T so that virtual UCS and Brazilian tests show the target E, "
           "nu,\n"
           "sigma_c, sigma_t (docs/calibration.md). Writes PARAMS.yaml, a report PARAMS_report.md\n"
           "with plots, the verification tests in PARAMS_runs/, and a journal PARAMS.yaml.journal\n"
           "of finished runs: the same command after an interruption repeats none of them.\n"
           "Exit codes: 0 calibrated within tolerance, 2 bad input, 3 target unreachable with\n"
           "this contact model (PARAMS.yaml still written, status: unreachable), 1 otherwise.\n"
           "  -o PARAMS.yaml     parameter file (default results/<target>_params.yaml)\n"
           "  --threads N        packings simulated at once (results are identical for any N)\n"
           "  -h, --help         this help\n";
  if (command == "verify")
    return "usage: rockdem verify PARAMS.yaml [--seeds N] [--first-seed S] [--rate R]\n"
           "                     [-o REPORT.yaml] [--threads N]\n"
           "Reruns the full UCS and Brazilian tests of a parameter file on N fresh packings\n"
           "(seeds 1001.., never used in fitting) and compares the means with the targets.\n"
           "Where it reruns packings the file verified, it also gives the change against the\n"
           "file's own values, paired packing by packing (change_against_file).\n"
           "Exit codes: 0 within tolerance, 3 outside it, 2 bad input, 1 otherwise.\n"
           "  --seeds N          packings (default: the file's verification seeds)\n"
           "  --first-seed S     the packings are S, S+1, .. (default 1001); with a later S,\n"
           "                     packings no earlier check has seen (none may be a fitting one)\n"
           "  --rate R           dimensionless loading rate of the tests, in [1e-4, 0.05]\n"
           "                     (default: the file's); half the file's rate checks that its\n"
           "                     strengths are quasi-static\n"
           "  -o REPORT.yaml     report (default results/<params>_verify.yaml)\n"
           "  --threads N        packings simulated at once\n"
           "  -h, --help         this help\n";
  if (command == "cut")
    return "usage: rockdem cut CASE.yaml [-o RESULT.yaml] [--set key=value ...] [--threads N]\n"
           "                  [--restart RESULT_checkpoint.h5]\n"
           "Cutting test (docs/cutting.md): a rigid pick or disc cutter (or an STL tool) moving\n"
           "through a bonded block of calibrated rock. Writes the three force components as CSV\n"
           "and PNG, mean and peak forces over the steady part, the analytical models' forces\n"
           "(Evans, Goktan; CSM), specific energy, broken bonds, chips with their size\n"
           "distribution, and HDF5 + XDMF snapshots of particles and tool. Writes an HDF5\n"
           "checkpoint next to the result every output.checkpoint_interval (10 min); --restart\n"
           "continues from it with the same command and ends with the same result.\n" +
           common;
  return "usage: rockdem COMMAND [options]\n"
         "commands:\n"
         "  ucs CONFIG.yaml         virtual unconfined compression test\n"
         "  brazilian CONFIG.yaml   virtual Brazilian (indirect tension) test\n"
         "  triaxial CONFIG.yaml    virtual triaxial test (servo-confined prism)\n"
         "  bench [CONFIG.yaml]     kernel speed (sizes, threads, passes, memory, bandwidth)\n"
         "  stability               where the time-step estimate is safe (stress test)\n"
         "  calibrate TARGET.yaml   fit micro-parameters to a rock's E, nu, sigma_c, sigma_t\n"
         "  verify PARAMS.yaml      check a parameter file on fresh packings\n"
         "  cut CASE.yaml           cutting test: pick or disc cutter forces on calibrated rock\n"
         "Run 'rockdem COMMAND --help' for a command's options. Exit codes: 0 success,\n"
         "2 bad input (nothing written), 1 anything else (e.g. a numerical instability).\n";
}

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine c;
  for (int k = 0; k < argc; ++k) c.joined += std::string(k ? " " : "") + argv[k];
  if (argc < 2) {
    c.help = true;
    return c;
  }
  c.command = argv[1];
  if (c.command == "-h" || c.command == "--help") {
    c.command.clear();
    c.help = true;
    return c;
  }
  if (c.command != "ucs" && c.command != "brazilian" && c.command != "triaxial" &&
      c.command != "bench" && c.command != "calibrate" && c.command != "verify" &&
      c.command != "stability" && c.command != "cut")
    throw io::InputError("command line: unknown command '" + c.command +
                         "' (ucs, brazilian, triaxial, bench, stability, calibrate, verify, cut)");
  const bool lab = c.command == "ucs" || c.command == "brazilian" || c.command == "triaxial" ||
                   c.command == "bench" || c.command == "cut";
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](const char* flag) -> std::string {
      if (k + 1 >= argc)
        throw io::InputError(std::string("command line: ") + flag + " needs a value");
      return argv[++k];
    };
    if (a == "-h" || a == "--help") {
      c.help = true;
    } else if (a == "-o" || a == "--output") {
      c.output = value("-o");
    } else if (a == "--set" && lab) {
      const std::string kv = value("--set");
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw io::InputError("command line: --set '" + kv + "' must be key=value");
      c.sets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else if (a == "--seeds" && c.command == "verify") {
      c.seeds = static_cast<int>(parse_long("--seeds", value("--seeds"), 1, 1000));
    } else if (a == "--first-seed" && c.command == "verify") {
      c.first_seed =
          parse_long("--first-seed", value("--first-seed"), 0, calibrate::kMaxPackingSeed);
    } else if (a == "--rate" && c.command == "verify") {
      c.rate = parse_double("--rate", value("--rate"), calibrate::kMinDimensionlessRate,
                            calibrate::kMaxDimensionlessRate);
    } else if (a == "--seed" && lab) {
      c.seed = parse_long("--seed", value("--seed"), 0, 1L << 40);
    } else if (a == "--restart" && c.command == "cut") {
      c.restart = value("--restart");
    } else if (a == "--sizes" && c.command == "bench") {
      c.bench_sizes = value("--sizes");
    } else if (a == "--steps" && c.command == "bench") {
      c.bench_steps = parse_long("--steps", value("--steps"), 1, 100000000);
    } else if (a == "--shuffled" && c.command == "bench") {
      c.bench_shuffled = true;
    } else if (a == "--morton" && c.command == "bench") {
      c.bench_morton = true;
    } else if (a == "--skips" && c.command == "bench") {
      c.bench_skips = true;
    } else if (a == "--sse2" && c.command == "bench") {
      c.bench_sse2 = true;
    } else if (a == "--scalar-contacts" && c.command == "bench") {
      c.bench_scalar_contacts = true;
    } else if (a == "--threads" && c.command == "bench") {
      c.bench_threads = value("--threads");
      if (c.bench_threads.find(',') == std::string::npos)
        c.threads = static_cast<int>(parse_long("--threads", c.bench_threads, 1, 1024));
    } else if (a == "--threads") {
      c.threads = static_cast<int>(parse_long("--threads", value("--threads"), 1, 1024));
    } else if (!a.empty() && a[0] == '-') {
      throw io::InputError("command line: unknown option '" + a + "'");
    } else if (c.config.empty()) {
      c.config = a;
    } else {
      throw io::InputError("command line: unexpected argument '" + a + "'");
    }
  }
  if (!c.help && c.config.empty() && c.command != "bench" && c.command != "stability")
    throw io::InputError("command line: " + c.command + " needs " +
                         (c.command == "calibrate" ? "a TARGET.yaml"
                          : c.command == "verify"  ? "a PARAMS.yaml"
                                                   : "a CONFIG.yaml"));
  return c;
}

}  // namespace rockdem::app
