#include "calibrate/lab_measure.hpp"

#include <cmath>

namespace rockdem::calibrate {

double least_squares_slope(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = x.size();
  if (n < 2) return 0.0;
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < n; ++k) mx += x[k], my += y[k];
  mx /= n;
  my /= n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
  }
  return sxx > 0.0 ? sxy / sxx : 0.0;
}

StrainGauge::StrainGauge(const kernel::Particles& p, int axis, double lo, double hi) : axis_(axis) {
  double sum = 0.0;
  section_centre_.setZero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double s = p.position[i][axis];
    if (s < lo || s > hi) continue;
    index_.push_back(static_cast<int>(i));
    reference_.push_back(p.position[i]);
    sum += s;
    section_centre_ += p.position[i];
  }
  centre_ = index_.empty() ? 0.0 : sum / index_.size();
  if (!index_.empty()) section_centre_ /= static_cast<double>(index_.size());
}

double StrainGauge::axial_strain(const kernel::Particles& p) const {
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < index_.size(); ++k) {
    const double s = reference_[k][axis_] - centre_;
    num += (p.position[index_[k]][axis_] - reference_[k][axis_]) * s;
    den += s * s;
  }
  return den > 0.0 ? -num / den : 0.0;
}

double StrainGauge::lateral_strain(const kernel::Particles& p) const {
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < index_.size(); ++k) {
    Vec3 r0 = reference_[k] - section_centre_, r = p.position[index_[k]] - section_centre_;
    r0[axis_] = 0.0;
    r[axis_] = 0.0;
    const double rho0 = r0.norm();
    if (rho0 <= 0.0) continue;
    num += (r.dot(r0) / rho0 - rho0) * rho0;  // radial displacement times radius
    den += rho0 * rho0;
  }
  return den > 0.0 ? num / den : 0.0;
}

std::pair<std::size_t, std::size_t> fit_window(std::span<const double> stress, std::size_t peak,
                                               double low, double high) {
  if (peak >= stress.size()) return {0, 0};
  const double p = stress[peak];
  std::size_t first = peak + 1, last = 0;
  for (std::size_t k = 0; k <= peak; ++k) {
    if (stress[k] >= low * p && first > peak) first = k;
    if (stress[k] <= high * p) last = k + 1;
    if (stress[k] > high * p && first <= peak) break;
  }
  if (first > peak || last <= first + 2) return {0, 0};
  return {first, last};
}

}  // namespace rockdem::calibrate
