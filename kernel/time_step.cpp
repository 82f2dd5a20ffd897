#include "kernel/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rockdem::kernel {

double interaction_frequency(double k_n, double k_T, double mi, double Ji, double ai, double mj,
                             double Jj, double aj, double k_roll) {
  const bool second = mj > 0.0;  // a wall or a tool: infinite mass and inertia
  const double inv_m = 1.0 / mi + (second ? 1.0 / mj : 0.0);
  const double inv_rot = ai * ai / Ji + (second ? aj * aj / Jj : 0.0);
  double tangential = k_T * (inv_m + inv_rot);
  if (k_roll > 0.0) {
    const double rolling = k_roll * (1.0 / Ji + (second ? 1.0 / Jj : 0.0));
    const double coupling = (second ? aj / Jj : 0.0) - ai / Ji;
    const double half_sum = 0.5 * (tangential + rolling), half_diff = 0.5 * (tangential - rolling);
    tangential = half_sum + std::sqrt(half_diff * half_diff + k_T * k_roll * coupling * coupling);
  }
  return std::sqrt(std::max(k_n * inv_m, tangential));
}

double estimate_max_frequency(std::span<const InteractionStiffness> interactions,
                              std::span<const double> mass, std::span<const double> inertia,
                              TimeStepEstimate estimate) {
  std::vector<int> count(mass.size(), 0);
  if (estimate == TimeStepEstimate::kElement)
    for (const auto& c : interactions) {
      ++count[c.i];
      if (c.j >= 0) ++count[c.j];
    }
  double omega = 0.0;
  for (const auto& c : interactions) {
    const double zi = std::max(1, count[c.i]);
    double mj = 0.0, Jj = 0.0;
    if (c.j >= 0) {
      const double zj = std::max(1, count[c.j]);
      mj = mass[c.j] / zj;
      Jj = inertia[c.j] / zj;
    }
    omega = std::max(omega, interaction_frequency(c.k_n, c.k_T, mass[c.i] / zi, inertia[c.i] / zi,
                                                  c.arm_i, mj, Jj, c.arm_j, c.k_roll));
  }
  return omega;
}

double critical_time_step(double omega_max, double viscous_ratio, double local_damping) {
  if (omega_max <= 0.0) return std::numeric_limits<double>::infinity();
  return 2.0 / omega_max * (std::sqrt(1.0 + viscous_ratio * viscous_ratio) - viscous_ratio) /
         std::sqrt(1.0 + local_damping);
}

}  // namespace rockdem::kernel
