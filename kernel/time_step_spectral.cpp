#include "kernel/time_step_spectral.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "kernel/splitmix64.hpp"

namespace rockdem::kernel {

bool SpectralOptions::IsValid(std::string* error) const {
  std::ostringstream s;
  if (max_iterations < 4 || max_iterations > 1000)
    s << "max_iterations = " << max_iterations << " is outside [4, 1000]";
  else if (!(tolerance > 0.0 && tolerance < 1.0))
    s << "tolerance = " << tolerance << " is outside (0, 1)";
  else
    return true;
  *error = s.str();
  return false;
}

namespace {

// A vector of the system: translations of every body, then rotations.
struct Motion {
  std::vector<Vec3> u, theta;
  explicit Motion(std::size_t n) : u(n, Vec3::Zero()), theta(n, Vec3::Zero()) {}
  double dot(const Motion& o) const {
    double s = 0.0;
    for (std::size_t a = 0; a < u.size(); ++a) s += u[a].dot(o.u[a]) + theta[a].dot(o.theta[a]);
    return s;
  }
  void add(double f, const Motion& o) {
    for (std::size_t a = 0; a < u.size(); ++a) {
      u[a] += f * o.u[a];
      theta[a] += f * o.theta[a];
    }
  }
  void scale(double f) {
    for (std::size_t a = 0; a < u.size(); ++a) {
      u[a] *= f;
      theta[a] *= f;
    }
  }
};

// K v over the interactions: each spring's force on its contact point, and the moments about
// the centres at their arms. Serial, so the sum and the estimate do not depend on threads.
void apply_stiffness(std::span<const LinearInteraction> springs, const Motion& v, Motion& out) {
  for (auto& x : out.u) x.setZero();
  for (auto& x : out.theta) x.setZero();
  for (const auto& s : springs) {
    const bool body_j = s.j >= 0;
    const Vec3 uj = body_j ? v.u[s.j] : Vec3::Zero();
    const Vec3 tj = body_j ? v.theta[s.j] : Vec3::Zero();
    const Vec3& n = s.normal;
    const Vec3 d = uj - v.u[s.i] - (s.arm_i * v.theta[s.i] + s.arm_j * tj).cross(n);
    const double dn = n.dot(d);
    const Vec3 g = s.k_n * dn * n + s.k_T * (d - dn * n);
    const Vec3 lever = g.cross(n);
    out.u[s.i] -= g;
    out.theta[s.i] += s.arm_i * lever;
    Vec3 roll = Vec3::Zero();
    if (s.k_roll > 0.0) {
      const Vec3 relative = v.theta[s.i] - tj;
      roll = s.k_roll * (relative - relative.dot(n) * n);
      out.theta[s.i] += roll;
    }
    if (!body_j) continue;
    out.u[s.j] += g;
    out.theta[s.j] += s.arm_j * lever - roll;
  }
}

}  // namespace

SpectralEstimate spectral_max_frequency(std::span<const LinearInteraction> springs,
                                        std::span<const double> mass,
                                        std::span<const double> inertia,
                                        std::span<const unsigned char> fixed,
                                        const SpectralOptions& options) {
  if (std::string error; !options.IsValid(&error))
    throw std::invalid_argument("spectral_max_frequency: " + error);
  const std::size_t n = mass.size();
  // The symmetric form S K S, S = M^-1/2 (0 for a fixed body), has the eigenvalues of M^-1 K.
  std::vector<double> s_u(n), s_theta(n);
  for (std::size_t a = 0; a < n; ++a) {
    const bool held = !fixed.empty() && fixed[a];
    s_u[a] = held ? 0.0 : 1.0 / std::sqrt(mass[a]);
    s_theta[a] = held ? 0.0 : 1.0 / std::sqrt(inertia[a]);
  }
  auto scale_by_s = [&](Motion& v) {
    for (std::size_t a = 0; a < n; ++a) {
      v.u[a] *= s_u[a];
      v.theta[a] *= s_theta[a];
    }
  };
  Motion q(n), previous(n), w(n), scaled(n);
  std::uint64_t state = options.seed * 0x2545F4914F6CDD1DULL + 7;
  auto uniform = [&] {
    const double x = 2.0 * unit_interval(splitmix64(state)) - 1.0;
    state += 0x9e3779b97f4a7c15ULL;
    return x;
  };
  for (std::size_t a = 0; a < n; ++a)
    for (int c = 0; c < 3; ++c) {
      q.u[a][c] = s_u[a] > 0.0 ? uniform() : 0.0;
      q.theta[a][c] = s_theta[a] > 0.0 ? uniform() : 0.0;
    }
  SpectralEstimate e;
  const double start = std::sqrt(q.dot(q));
  if (springs.empty() || start == 0.0) return e;
  q.scale(1.0 / start);
  // Plain Lanczos: without reorthogonalisation converged Ritz values repeat as ghosts, but
  // none exceeds the spectrum, and the largest converges first.
  std::vector<double> alpha, beta;
  double beta_previous = 0.0;
  for (int k = 0; k < options.max_iterations; ++k) {
    scaled = q;
    scale_by_s(scaled);
    apply_stiffness(springs, scaled, w);
    scale_by_s(w);
    w.add(-beta_previous, previous);
    alpha.push_back(q.dot(w));
    w.add(-alpha.back(), q);
    beta.push_back(std::sqrt(w.dot(w)));
    const auto m = static_cast<Eigen::Index>(alpha.size());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> t;
    const Eigen::VectorXd diagonal = Eigen::Map<const Eigen::VectorXd>(alpha.data(), m);
    const Eigen::VectorXd sub = Eigen::Map<const Eigen::VectorXd>(beta.data(), m - 1);
    if (m == 1) {
      e.ritz = alpha[0];
      e.residual = beta[0];
    } else {
      t.computeFromTridiagonal(diagonal, sub);
      e.ritz = t.eigenvalues()(m - 1);
      e.residual = beta.back() * std::abs(t.eigenvectors()(m - 1, m - 1));
    }
    e.iterations = k + 1;
    if (beta.back() <= 0.0 || (k >= 3 && e.residual <= options.tolerance * e.ritz)) break;
    previous = q;
    q = w;
    q.scale(1.0 / beta.back());
    beta_previous = beta.back();
  }
  e.omega = std::sqrt(std::max(0.0, e.ritz + e.residual));
  return e;
}

}  // namespace rockdem::kernel
