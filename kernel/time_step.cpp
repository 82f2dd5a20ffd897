#include "kernel/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rockdem::kernel {

double interaction_frequency(double k_n, double k_T, double mi, double Ji, double ri, double mj,
                             double Jj, double rj) {
  const double inv_m = 1.0 / mi + (mj > 0.0 ? 1.0 / mj : 0.0);
  const double inv_rot = ri * ri / Ji + (Jj > 0.0 ? rj * rj / Jj : 0.0);
  return std::sqrt(std::max(k_n * inv_m, k_T * (inv_m + inv_rot)));
}

double estimate_max_frequency(std::span<const InteractionStiffness> interactions,
                              std::span<const double> mass, std::span<const double> inertia,
                              std::span<const double> radius, TimeStepEstimate estimate) {
  std::vector<int> count(mass.size(), 0);
  if (estimate == TimeStepEstimate::kElement)
    for (const auto& c : interactions) {
      ++count[c.i];
      if (c.j >= 0) ++count[c.j];
    }
  double omega = 0.0;
  for (const auto& c : interactions) {
    const double zi = std::max(1, count[c.i]);
    double mj = 0.0, Jj = 0.0, rj = 0.0;
    if (c.j >= 0) {
      const double zj = std::max(1, count[c.j]);
      mj = mass[c.j] / zj;
      Jj = inertia[c.j] / zj;
      rj = radius[c.j];
    }
    omega = std::max(omega, interaction_frequency(c.k_n, c.k_T, mass[c.i] / zi, inertia[c.i] / zi,
                                                  radius[c.i], mj, Jj, rj));
  }
  return omega;
}

double critical_time_step(double omega_max, double viscous_ratio, double local_damping) {
  if (omega_max <= 0.0) return std::numeric_limits<double>::infinity();
  return 2.0 / omega_max * (std::sqrt(1.0 + viscous_ratio * viscous_ratio) - viscous_ratio) /
         std::sqrt(1.0 + local_damping);
}

}  // namespace rockdem::kernel
