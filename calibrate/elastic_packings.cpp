#include "calibrate/elastic_packings.hpp"

#include <algorithm>
#include <stdexcept>

#include "calibrate/balanced_runs.hpp"
#include "calibrate/lab_config.hpp"

namespace rockdem::calibrate {
namespace {

bool holds(const std::vector<std::uint64_t>& seeds, std::uint64_t s) {
  return std::find(seeds.begin(), seeds.end(), s) != seeds.end();
}

double mean_of_first(const std::vector<double>& values, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += values[i];
  return sum / static_cast<double>(n);
}

}  // namespace

std::vector<std::uint64_t> elastic_seeds(const std::vector<std::uint64_t>& full, int count,
                                         const std::vector<std::uint64_t>& avoid) {
  std::vector<std::uint64_t> seeds = full;
  if (full.empty()) return seeds;
  std::uint64_t next = *std::max_element(full.begin(), full.end());
  while (static_cast<int>(seeds.size()) < count) {
    ++next;
    if (next > static_cast<std::uint64_t>(kMaxPackingSeed))
      throw std::invalid_argument("elastic packings run past the largest packing seed");
    if (!holds(full, next) && !holds(avoid, next)) seeds.push_back(next);
  }
  return seeds;
}

ElasticCarry carry_to_elastic_packings(const std::vector<double>& full_E,
                                       const std::vector<double>& full_nu,
                                       const std::vector<double>& elastic_E,
                                       const std::vector<double>& elastic_nu, Statistic* E,
                                       Statistic* nu) {
  const std::size_t n = full_E.size();
  if (n == 0 || full_nu.size() != n || elastic_E.size() < n ||
      elastic_nu.size() != elastic_E.size())
    throw std::invalid_argument(
        "carry_to_elastic_packings: the elastic packings must hold the "
        "full tests' packings first");
  ElasticCarry c;
  c.modulus_factor = mean_of_first(full_E, n) / mean_of_first(elastic_E, n);
  c.poisson_offset = mean_of_first(full_nu, n) - mean_of_first(elastic_nu, n);
  std::vector<double> e, v;
  for (double x : elastic_E) e.push_back(x * c.modulus_factor);
  for (double x : elastic_nu) v.push_back(x + c.poisson_offset);
  *E = statistic_of(e);
  *nu = statistic_of(v);
  return c;
}

std::vector<ProbeResult> run_elastic_probes(const CalibrationSetup& setup,
                                            const MicroParameters& micro,
                                            const std::vector<std::uint64_t>& seeds,
                                            Journal& journal) {
  std::vector<ProbeResult> runs(seeds.size());
  run_balanced(seeds.size(), [&](std::size_t i) {
    runs[i] = run_probe(setup, micro, seeds[i], ProbeKind::kElastic, journal);
  });
  return runs;
}

}  // namespace rockdem::calibrate
