#include "app/calibrate_commands.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "calibrate/calibration.hpp"
#include "calibrate/calibration_report.hpp"
#include "calibrate/elastic_packings.hpp"
#include "calibrate/params_file.hpp"
#include "io/atomic_file.hpp"
#include "io/config_node.hpp"

namespace rockdem::app {
namespace {

namespace fs = std::filesystem;
using namespace rockdem::calibrate;

std::string stem(const std::string& path) {
  return (fs::path(path).parent_path() / fs::path(path).stem()).string();
}

// Terminal: each event on its own line; always: the same lines in the log file. A resumed
// calibration appends to the log of the run it continues; a fresh one starts a new log (an
// old run's lines ahead of its own made a shipped log read as two calibrations).
class EventLog {
 public:
  EventLog(const std::string& path, bool resuming)
      : out_(path, resuming ? std::ios::app : std::ios::trunc), tty_(::isatty(2)) {}
  void operator()(const std::string& line) {
    const std::lock_guard lock(mutex_);
    out_ << line << '\n';
    out_.flush();
    if (tty_) std::fprintf(stderr, "%s\n", line.c_str());
  }

 private:
  std::ofstream out_;
  bool tty_;
  std::mutex mutex_;
};

void print_table(const CalibrationTarget& g, const Achieved& a) {
  std::printf("%-9s %14s %14s %9s\n", "property", "target", "achieved", "error");
  std::printf("%-9s %10.0f MPa %10.0f MPa %+8.2f %%  (std %.0f MPa, n %d)\n", "E", g.E / 1e6,
              a.E.mean / 1e6, 100 * (a.E.mean / g.E - 1), a.E.std / 1e6, a.E.n);
  std::printf("%-9s %14.3f %14.3f %+9.4f    (std %.4f)\n", "nu", g.nu, a.nu.mean, a.nu.mean - g.nu,
              a.nu.std);
  std::printf("%-9s %10.1f MPa %10.1f MPa %+8.2f %%  (std %.1f MPa)\n", "sigma_c", g.sigma_c / 1e6,
              a.sigma_c.mean / 1e6, 100 * (a.sigma_c.mean / g.sigma_c - 1), a.sigma_c.std / 1e6);
  std::printf("%-9s %10.1f MPa %10.1f MPa %+8.2f %%  (std %.1f MPa)\n", "sigma_t", g.sigma_t / 1e6,
              a.sigma_t.mean / 1e6, 100 * (a.sigma_t.mean / g.sigma_t - 1), a.sigma_t.std / 1e6);
  if (!g.triaxial.active()) return;
  std::printf("%-9s %10.1f MPa %10.1f MPa %+8.2f %%  (std %.1f MPa; at sigma_3 %.3g MPa)\n",
              "sigma_1", g.triaxial.sigma_1 / 1e6, a.sigma_1.mean / 1e6,
              100 * (a.sigma_1.mean / g.triaxial.sigma_1 - 1), a.sigma_1.std / 1e6,
              g.triaxial.sigma_3 / 1e6);
}

// The rerun against the file's own verification, packing by packing (± a standard error).
void print_change(const AchievedChange& c) {
  if (c.sigma_c.pairs == 0) return;
  std::printf(
      "against the file's values on the %d packings both ran (paired): E %+.2f +- %.2f %%, "
      "nu %+.4f +- %.4f, sigma_c %+.2f +- %.2f %%, sigma_t %+.2f +- %.2f %%\n",
      c.sigma_c.pairs, 100 * c.E.mean, 100 * c.E.std_error, c.nu.mean, c.nu.std_error,
      100 * c.sigma_c.mean, 100 * c.sigma_c.std_error, 100 * c.sigma_t.mean,
      100 * c.sigma_t.std_error);
  if (c.E.pairs != c.sigma_c.pairs)
    std::printf("  (E and nu over the %d elastic packings both measured)\n", c.E.pairs);
  if (c.sigma_1.pairs > 0)
    std::printf("  and sigma_1 (triaxial) %+.2f +- %.2f %% on %d packings\n", 100 * c.sigma_1.mean,
                100 * c.sigma_1.std_error, c.sigma_1.pairs);
}

// E and ν on the file's elastic_packings a side (at least the rerun's full packings): the rerun's
// seeds, then further ones that no fitting test used. Empty where the file uses the full runs
// alone.
std::vector<std::uint64_t> rerun_elastic_seeds(const ParamsFile& params,
                                               const std::vector<std::uint64_t>& seeds,
                                               const std::string& file) {
  const int count = params.setup.elastic_packings;
  if (count <= static_cast<int>(seeds.size())) return {};
  std::vector<std::uint64_t> fitting = params.fit_elastic_seeds;
  if (fitting.empty())
    fitting = elastic_seeds_for(params.setup, params.fit_seeds, params.verify_seeds).fitting;
  for (std::uint64_t s : seeds)
    if (std::find(fitting.begin(), fitting.end(), s) != fitting.end())
      throw io::InputError(file + ": packing " + std::to_string(s) +
                           " measured the fit's E and nu (fitting.achieved.elastic_packings); "
                           "verification needs fresh packings");
  return elastic_seeds(seeds, count, fitting);
}

// --seeds N and --first-seed S pick consecutive packings; neither keeps the file's own list.
std::vector<std::uint64_t> verification_seeds(const ParamsFile& params, const CommandLine& cl) {
  if (cl.seeds <= 0 && cl.first_seed < 0) return params.verify_seeds;
  const std::size_t count =
      cl.seeds > 0 ? static_cast<std::size_t>(cl.seeds) : params.verify_seeds.size();
  const auto first = static_cast<std::uint64_t>(cl.first_seed >= 0 ? cl.first_seed : 1001);
  std::vector<std::uint64_t> seeds;
  for (std::size_t k = 0; k < count; ++k) seeds.push_back(first + k);
  return seeds;
}

}  // namespace

int run_calibrate(const CommandLine& cl) {
  const auto start = std::chrono::steady_clock::now();
  if (cl.threads > 0) omp_set_num_threads(cl.threads);
  const CalibrationTarget target = read_target(io::ConfigNode::load_file(cl.config));
  const std::string output = cl.output.empty()
                                 ? "results/" + fs::path(cl.config).stem().string() + "_params.yaml"
                                 : cl.output;
  CalibrationOptions options = options_for(target);
  if (!fs::path(output).parent_path().empty())
    fs::create_directories(fs::path(output).parent_path());
  options.output_dir = stem(output) + "_runs";
  fs::create_directories(options.output_dir);
  Journal journal(output + ".journal");
  EventLog log(stem(output) + "_log.txt", journal.size() > 0);
  options.progress = [&log](const std::string& line) { log(line); };
  if (journal.size())
    log("resuming: " + std::to_string(journal.size()) + " finished runs in " + journal.path());
  const CalibrationOutcome outcome = calibrate::calibrate(target, options, journal);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_params(output, target, options, outcome,
               {cl.config, cl.joined, omp_get_max_threads(), seconds});
  write_calibration_report(stem(output) + "_report.md", target, options, outcome, output);
  std::printf("%s: %s (%d strength probes, %d elastic probes, %d verification runs, %.0f s)\n",
              target.rock.c_str(), status_name(outcome.status), outcome.strength_runs,
              outcome.elastic_runs, outcome.verify_runs, seconds);
  print_table(target, outcome.verified);
  for (const auto& line :
       noise_lines(target, achieved_noise(target, outcome.fitted, outcome.verified),
                   options.setup.discs_per_packing))
    std::printf("%s\n", line.c_str());
  for (const auto& u : outcome.unmet) std::printf("unreachable: %s\n", u.c_str());
  if (!outcome.suggestion.empty()) std::printf("model option: %s\n", outcome.suggestion.c_str());
  if (!outcome.undetermined.empty()) std::printf("near-tie: %s\n", outcome.undetermined.c_str());
  std::printf("parameters: %s\nreport: %s\n", output.c_str(),
              (stem(output) + "_report.md").c_str());
  switch (outcome.status) {
    case CalibrationStatus::kCalibrated:
      return 0;
    case CalibrationStatus::kUnreachable:
      return 3;
    case CalibrationStatus::kUnverified:
      std::fprintf(stderr,
                   "rockdem: error: the fit met the targets on the fitting packings but the "
                   "fresh verification packings are outside the tolerance (see %s)\n",
                   output.c_str());
      return 1;
  }
  return 1;
}

int run_verify(const CommandLine& cl) {
  if (cl.threads > 0) omp_set_num_threads(cl.threads);
  const ParamsFile params = read_params(io::ConfigNode::load_file(cl.config));
  CalibrationSetup setup = params.setup;
  if (cl.rate > 0.0) setup.dimensionless_rate = cl.rate;
  const std::vector<std::uint64_t> seeds = verification_seeds(params, cl);
  const std::string shared =
      shared_packing(params.fit_seeds, seeds, params.setup.discs_per_packing);
  if (!shared.empty())
    throw io::InputError(cl.config + ": " + shared + " (fitting.seeds); verification needs " +
                         "fresh packings");
  const std::vector<std::uint64_t> elastic = rerun_elastic_seeds(params, seeds, cl.config);
  if (!elastic.empty() && !(setup.elastic_strain > 0.0))
    setup.elastic_strain = elastic_strain_for(params.target);
  const std::string output = cl.output.empty()
                                 ? "results/" + fs::path(cl.config).stem().string() + "_verify.yaml"
                                 : cl.output;
  Journal journal("");
  const bool tty = ::isatty(2);
  // Each test's result and curve go next to the report, as `calibrate` writes its own.
  const std::string runs = stem(output) + "_runs";
  fs::create_directories(runs);
  const Achieved a = verify(
      setup, params.micro, seeds, journal, nullptr, nullptr,
      [tty](const std::string& line) {
        if (tty) std::fprintf(stderr, "%s\n", line.c_str());
      },
      runs, elastic);
  const bool within = within_tolerance(params.target, a);
  const AchievedChange change =
      params.verified.E.n > 0 ? achieved_change(params.verify_seeds, params.verified, seeds, a)
                              : AchievedChange{};
  // The file's fitting packings: their count sets the fit's share of the error; the scatter
  // pools the rerun's and the file's own verification values (same micro-parameters). Where
  // the rerun shares packings with the file those enter twice, a small bias; left out, a rerun
  // of two packings judged its miss by one degree of freedom ("-48 standard errors", stop 48).
  Achieved fitted;
  for (Statistic* s : {&fitted.E, &fitted.nu, &fitted.sigma_c, &fitted.sigma_t})
    s->n = static_cast<int>(params.fit_seeds.size());
  if (!params.fit_elastic_seeds.empty())
    fitted.E.n = fitted.nu.n = static_cast<int>(params.fit_elastic_seeds.size());
  const AchievedNoise noise = achieved_noise(params.target, fitted, a, &params.verified);
  io::write_file_atomically(output, verify_report_yaml(params, a, seeds, within,
                                                       setup.dimensionless_rate, change, noise));
  std::printf("%s: %s on %zu fresh packings at dimensionless rate %g (the file's: %g)\n",
              params.rock.c_str(), within ? "within tolerance" : "OUTSIDE tolerance", seeds.size(),
              setup.dimensionless_rate, params.setup.dimensionless_rate);
  print_table(params.target, a);
  for (const auto& line : noise_lines(params.target, noise, setup.discs_per_packing))
    std::printf("%s\n", line.c_str());
  print_change(change);
  std::printf("report: %s (each test's result and curve in %s)\n", output.c_str(), runs.c_str());
  return within ? 0 : 3;
}

}  // namespace rockdem::app
