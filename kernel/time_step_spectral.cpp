#include "kernel/time_step_spectral.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "kernel/splitmix64.hpp"

namespace rockdem::kernel {

bool SpectralOptions::IsValid(std::string* error) const {
  std::ostringstream s;
  if (max_iterations < 4 || max_iterations > 1000)
    s << "max_iterations = " << max_iterations << " is outside [4, 1000]";
  else if (!(tolerance > 0.0 && tolerance < 1.0))
    s << "tolerance = " << tolerance << " is outside (0, 1)";
  else if (parallel_threshold < 0)
    s << "parallel_threshold = " << parallel_threshold << " is outside [0, inf)";
  else
    return true;
  *error = s.str();
  return false;
}

namespace {

// A vector of the system over the moving bodies (in body order): translations, then rotations.
struct Motion {
  std::vector<Vec3> u, theta;
  long parallel_threshold;  // the updates go on the threads above this many bodies
  Motion(std::size_t n, long threshold)
      : u(n, Vec3::Zero()), theta(n, Vec3::Zero()), parallel_threshold(threshold) {}
  // Serial and in body order: an OpenMP reduction moved the Ritz value by two units in the
  // last place at three threads (stop 48), and a resumed run must get the step it had.
  double dot(const Motion& o) const {
    double s = 0.0;
    for (std::size_t a = 0; a < u.size(); ++a) s += u[a].dot(o.u[a]) + theta[a].dot(o.theta[a]);
    return s;
  }
  void add(double f, const Motion& o) {
    const long n = static_cast<long>(u.size());
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
    for (long a = 0; a < n; ++a) {
      u[a] += f * o.u[a];
      theta[a] += f * o.theta[a];
    }
  }
  void scale(double f) {
    const long n = static_cast<long>(u.size());
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
    for (long a = 0; a < n; ++a) {
      u[a] *= f;
      theta[a] *= f;
    }
  }
};

// The springs' ends among the moving bodies, and the bodies split into contiguous chunks,
// one a thread, each with the springs that reach it in spring order. Held bodies do not move,
// so they leave the vectors: their entries were zeros.
struct Incidence {
  std::vector<double> s_u, s_theta;     // M^-1/2 of each moving body [kg^-1/2], [(kg m^2)^-1/2]
  std::vector<int> end_i, end_j;        // per spring: the moving body, or -1 (ground or held)
  std::vector<int> chunk_start;         // chunk c holds bodies [chunk_start[c], chunk_start[c + 1])
  std::vector<std::vector<int>> reach;  // per chunk (when there are several): its springs
};

Incidence build_incidence(std::span<const LinearInteraction> springs, std::span<const double> mass,
                          std::span<const double> inertia, std::span<const unsigned char> fixed,
                          long parallel_threshold) {
  Incidence x;
  std::vector<int> moving_index(mass.size(), -1);
  for (std::size_t a = 0; a < mass.size(); ++a) {
    if (!fixed.empty() && fixed[a]) continue;
    moving_index[a] = static_cast<int>(x.s_u.size());
    x.s_u.push_back(1.0 / std::sqrt(mass[a]));
    x.s_theta.push_back(1.0 / std::sqrt(inertia[a]));
  }
  x.end_i.resize(springs.size());
  x.end_j.resize(springs.size());
  for (std::size_t k = 0; k < springs.size(); ++k) {
    x.end_i[k] = moving_index[springs[k].i];
    x.end_j[k] = springs[k].j >= 0 ? moving_index[springs[k].j] : -1;
  }
  const long n = static_cast<long>(x.s_u.size());
  const int chunks = range_count(static_cast<long>(springs.size()), parallel_threshold);
  for (long start : contiguous_ranges(n, chunks)) x.chunk_start.push_back(static_cast<int>(start));
  if (chunks == 1) return x;
  auto chunk_of = [&](int body) {
    return static_cast<int>(std::upper_bound(x.chunk_start.begin(), x.chunk_start.end(), body) -
                            x.chunk_start.begin()) -
           1;
  };
  x.reach.resize(chunks);
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const int ci = x.end_i[k] >= 0 ? chunk_of(x.end_i[k]) : -1;
    const int cj = x.end_j[k] >= 0 ? chunk_of(x.end_j[k]) : -1;
    if (ci >= 0) x.reach[ci].push_back(static_cast<int>(k));
    if (cj >= 0 && cj != ci) x.reach[cj].push_back(static_cast<int>(k));
  }
  return x;
}

// w = S K S v - beta previous, S = M^-1/2. K v sums each spring's force on its contact point
// and the moments about the centres at their arms. Each chunk adds to its own bodies only, in
// spring order (a spring between two chunks is computed by both), so every body's sum has
// the bits of the serial loop over the springs for any number of threads.
void apply_system(std::span<const LinearInteraction> springs, const Incidence& x, const Motion& v,
                  double beta, const Motion& previous, Motion& w) {
  const int chunks = static_cast<int>(x.chunk_start.size()) - 1;
#pragma omp parallel for schedule(static, 1) if (chunks > 1)
  for (int c = 0; c < chunks; ++c) {
    const int lo = x.chunk_start[c], hi = x.chunk_start[c + 1];
    for (int a = lo; a < hi; ++a) {
      w.u[a].setZero();
      w.theta[a].setZero();
    }
    auto add_spring = [&](std::size_t k) {
      const auto& s = springs[k];
      const int i = x.end_i[k], j = x.end_j[k];
      const Vec3 ui = i >= 0 ? Vec3(v.u[i] * x.s_u[i]) : Vec3::Zero();
      const Vec3 ti = i >= 0 ? Vec3(v.theta[i] * x.s_theta[i]) : Vec3::Zero();
      const Vec3 uj = j >= 0 ? Vec3(v.u[j] * x.s_u[j]) : Vec3::Zero();
      const Vec3 tj = j >= 0 ? Vec3(v.theta[j] * x.s_theta[j]) : Vec3::Zero();
      const Vec3& n = s.normal;
      const Vec3 d = uj - ui - (s.arm_i * ti + s.arm_j * tj).cross(n);
      const double dn = n.dot(d);
      const Vec3 g = s.k_n * dn * n + s.k_T * (d - dn * n);
      const Vec3 lever = g.cross(n);
      const bool own_i = i >= lo && i < hi, own_j = j >= lo && j < hi;
      if (own_i) {
        w.u[i] -= g;
        w.theta[i] += s.arm_i * lever;
      }
      Vec3 roll = Vec3::Zero();
      if (s.k_roll > 0.0 || s.k_twist > 0.0) {
        const Vec3 relative = ti - tj;
        const double twist = relative.dot(n);
        roll = s.k_roll * (relative - twist * n) + (s.k_twist * twist) * n;
        if (own_i) w.theta[i] += roll;
      }
      if (!own_j) return;
      w.u[j] += g;
      w.theta[j] += s.arm_j * lever - roll;
    };
    if (chunks == 1)
      for (std::size_t k = 0; k < springs.size(); ++k) add_spring(k);
    else
      for (const int k : x.reach[c]) add_spring(static_cast<std::size_t>(k));
    for (int a = lo; a < hi; ++a) {
      w.u[a] *= x.s_u[a];
      w.theta[a] *= x.s_theta[a];
      w.u[a] += -beta * previous.u[a];
      w.theta[a] += -beta * previous.theta[a];
    }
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
  const Incidence x = build_incidence(springs, mass, inertia, fixed, options.parallel_threshold);
  const std::size_t n = x.s_u.size();
  const long threshold = options.parallel_threshold;
  Motion q(n, threshold), previous(n, threshold), w(n, threshold);
  std::uint64_t state = options.seed * 0x2545F4914F6CDD1DULL + 7;
  auto uniform = [&] {
    const double value = 2.0 * unit_interval(splitmix64(state)) - 1.0;
    state += 0x9e3779b97f4a7c15ULL;
    return value;
  };
  for (std::size_t a = 0; a < n; ++a)
    for (int c = 0; c < 3; ++c) {
      q.u[a][c] = uniform();
      q.theta[a][c] = uniform();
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
    apply_system(springs, x, q, beta_previous, previous, w);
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
    std::swap(previous, q);
    std::swap(q, w);
    q.scale(1.0 / beta.back());
    beta_previous = beta.back();
  }
  e.omega = std::sqrt(std::max(0.0, e.ritz + e.residual));
  return e;
}

}  // namespace rockdem::kernel
