#include "calibrate/paired_change.hpp"

#include <cmath>
#include <stdexcept>

namespace rockdem::calibrate {

PairedChange paired_change(const std::vector<std::uint64_t>& stored_seeds,
                           const std::vector<double>& stored,
                           const std::vector<std::uint64_t>& rerun_seeds,
                           const std::vector<double>& rerun, bool relative) {
  if (stored.size() != stored_seeds.size() || rerun.size() != rerun_seeds.size())
    throw std::invalid_argument("paired_change: one value per seed expected");
  std::vector<double> changes;
  for (std::size_t i = 0; i < rerun_seeds.size(); ++i)
    for (std::size_t j = 0; j < stored_seeds.size(); ++j)
      if (stored_seeds[j] == rerun_seeds[i]) {
        changes.push_back(relative ? rerun[i] / stored[j] - 1.0 : rerun[i] - stored[j]);
        break;
      }
  PairedChange out;
  out.pairs = static_cast<int>(changes.size());
  if (changes.empty()) return out;
  const Statistic s = statistic_of(changes);
  out.mean = s.mean;
  out.std_error = s.n > 1 ? s.std / std::sqrt(static_cast<double>(s.n)) : 0.0;
  return out;
}

AchievedChange achieved_change(const std::vector<std::uint64_t>& stored_seeds,
                               const Achieved& stored,
                               const std::vector<std::uint64_t>& rerun_seeds,
                               const Achieved& rerun) {
  const auto change = [&](const Statistic& a, const Statistic& b, bool relative) {
    return paired_change(stored_seeds, a.values, rerun_seeds, b.values, relative);
  };
  // E and ν carried to elastic packings belong to those packings' seeds.
  const auto& stored_elastic = stored.elastic.seeds.empty() ? stored_seeds : stored.elastic.seeds;
  const auto& rerun_elastic = rerun.elastic.seeds.empty() ? rerun_seeds : rerun.elastic.seeds;
  const auto elastic_change = [&](const Statistic& a, const Statistic& b, bool relative) {
    return paired_change(stored_elastic, a.values, rerun_elastic, b.values, relative);
  };
  AchievedChange c{elastic_change(stored.E, rerun.E, true),
                   elastic_change(stored.nu, rerun.nu, false),
                   change(stored.sigma_c, rerun.sigma_c, true),
                   change(stored.sigma_t, rerun.sigma_t, true), PairedChange{}};
  if (stored.sigma_1.n > 0 && rerun.sigma_1.n > 0)
    c.sigma_1 = change(stored.sigma_1, rerun.sigma_1, true);
  return c;
}

}  // namespace rockdem::calibrate
