#include "calibrate/response_model.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

namespace rockdem::calibrate {
namespace {

template <typename T>
T evaluate(ResponseCurve::Form form, const T* c, double x, double z) {
  switch (form) {
    case ResponseCurve::Form::kPoisson:
      return (c[2] - x) / (c[0] + c[1] * x);
    case ResponseCurve::Form::kModulus:
      return c[0] * (1.0 + c[1] * x) / (1.0 + c[2] * x);
    case ResponseCurve::Form::kStrength:
      return c[0] * (1.0 - exp(-c[1] * x)) * exp(c[2] * z);
  }
  return T(0);
}

struct PointResidual {
  ResponseCurve::Form form;
  CurvePoint point;
  template <typename T>
  bool operator()(const T* c, T* residual) const {
    residual[0] = point.weight * (evaluate(form, c, point.x, point.z) - point.y);
    return true;
  }
};

// Defaults, and which coefficients a fit to only n points may move (most informative first).
std::array<double, 3> defaults(ResponseCurve::Form form) {
  switch (form) {
    case ResponseCurve::Form::kPoisson:
      return {3.0, 1.0, 1.1};
    case ResponseCurve::Form::kModulus:
      return {0.25, 3.0, 0.6};
    case ResponseCurve::Form::kStrength:
      return {1.0, 1.0, 0.3};  // g: measured, docs/calibration.md
  }
  return {};
}

}  // namespace

ResponseCurve::ResponseCurve(Form form) : form_(form), c_(defaults(form)) {}

double ResponseCurve::operator()(double x, double z) const {
  return evaluate(form_, c_.data(), x, z);
}

void ResponseCurve::fit(const std::vector<CurvePoint>& points) {
  if (points.empty()) return;
  c_ = defaults(form_);
  // The stretch exponent is fitted only from points spread over the stretch.
  double z_lo = points[0].z, z_hi = points[0].z;
  for (const auto& p : points) z_lo = std::min(z_lo, p.z), z_hi = std::max(z_hi, p.z);
  const bool spread = z_hi - z_lo > 0.15 && points.size() >= 3;
  const int used = form_ == Form::kStrength && !spread ? 2 : 3;
  // With one point only the scale moves; the shape coefficients keep their defaults.
  const int free_coefficients = std::min<int>(used, static_cast<int>(points.size()));
  if (form_ == Form::kModulus || form_ == Form::kStrength) {
    // Start the scale at the data so Levenberg-Marquardt starts close.
    double ratio = 0.0;
    for (const auto& p : points) ratio += p.y / evaluate(form_, c_.data(), p.x, p.z);
    c_[0] *= ratio / static_cast<double>(points.size());
  }
  ceres::Problem problem;
  for (const auto& p : points)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PointResidual, 1, 3>(new PointResidual{form_, p}), nullptr,
        c_.data());
  std::vector<int> fixed;
  if (form_ == Form::kStrength && !spread) fixed.push_back(2);
  // Order of freeing: Poisson c (zero crossing), a (scale), b; modulus A, C, B; strength S, a.
  const std::array<int, 3> order = form_ == Form::kPoisson   ? std::array{0, 2, 1}
                                   : form_ == Form::kModulus ? std::array{0, 2, 1}
                                                             : std::array{0, 1, 2};
  for (int k = free_coefficients; k < 3; ++k)
    if (std::find(fixed.begin(), fixed.end(), order[k]) == fixed.end()) fixed.push_back(order[k]);
  if (!fixed.empty() && fixed.size() < 3)
    problem.SetManifold(c_.data(), new ceres::SubsetManifold(3, fixed));
  if (fixed.size() == 3) return;
  // Keep the curves physical: positive scales and rates.
  if (form_ != Form::kPoisson) problem.SetParameterLowerBound(c_.data(), 0, 1e-9);
  if (form_ == Form::kStrength) {
    problem.SetParameterLowerBound(c_.data(), 1, 1e-3);
    problem.SetParameterLowerBound(c_.data(), 2, -1.0);
    problem.SetParameterUpperBound(c_.data(), 2, 1.0);
  }
  if (form_ == Form::kModulus) {
    problem.SetParameterLowerBound(c_.data(), 1, 0.0);
    problem.SetParameterLowerBound(c_.data(), 2, 0.0);
  }
  if (form_ == Form::kPoisson) {
    problem.SetParameterLowerBound(c_.data(), 0, 0.1);
    problem.SetParameterLowerBound(c_.data(), 1, -0.09);
  }
  ceres::Solver::Options options;
  options.max_num_iterations = 200;
  options.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
}

}  // namespace rockdem::calibrate
