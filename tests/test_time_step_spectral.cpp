// The Lanczos estimate of omega_max (kernel/time_step_spectral.hpp) against closed forms, and
// the central difference's stability limit at the step it gives.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <vector>

#include "io/checkpoint_file.hpp"
#include "kernel/simulation.hpp"
#include "kernel/splitmix64.hpp"
#include "kernel/time_step.hpp"
#include "kernel/time_step_spectral.hpp"
#include "test_helpers.hpp"

using namespace rockdem::kernel;

namespace {

constexpr double kRadius = 1e-3, kStiffness = 1e6, kDensity = 2500.0;
// The estimate adds the top Ritz value's residual, at most the tolerance (2e-3) of it, so
// omega may lie up to 1e-3 above an exact eigenvalue.
constexpr double kAtMost = 1e-3;

double sphere_mass() { return kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3); }

// Highest mode of a free chain of n equal masses and springs.
double chain_frequency(int n, double k, double m) {
  return 2.0 * std::sqrt(k / m) * std::sin(std::numbers::pi * (n - 1) / (2.0 * n));
}

}  // namespace

TEST(SpectralEstimate, FreeChainMatchesClosedForm) {
  const int n = 40;
  const double m = sphere_mass(), J = 0.4 * m * kRadius * kRadius;
  std::vector<LinearInteraction> springs;
  for (int a = 0; a + 1 < n; ++a) {
    LinearInteraction s;
    s.i = a;
    s.j = a + 1;
    s.k_n = kStiffness;
    springs.push_back(s);
  }
  std::vector<double> mass(n, m), inertia(n, J);
  const auto e = spectral_max_frequency(springs, mass, inertia, {});
  EXPECT_NEAR(e.omega / chain_frequency(n, kStiffness, m), 1.0, 2e-3) << e.iterations;
}

// A calibration's specimens have M^-1 K near 1e15 s^-2: the Lanczos vectors must be normalised
// by multiplying, not by adding (f - 1) x itself, which loses everything but the last digits
// (the first version did, and overestimated omega_max by up to 4 %). Scaling k by 4^8 must
// scale omega by 256 with the same iterations.
TEST(SpectralEstimate, ScalesWithTheStiffness) {
  const int n = 40;
  const double m = sphere_mass(), J = 0.4 * m * kRadius * kRadius;
  auto chain = [&](double k) {
    std::vector<LinearInteraction> springs;
    for (int a = 0; a + 1 < n; ++a) {
      LinearInteraction s;
      s.i = a;
      s.j = a + 1;
      s.normal = Vec3(1, 2, 2) / 3.0;
      s.arm_i = s.arm_j = kRadius;
      s.k_n = k;
      s.k_T = 0.3 * k;
      springs.push_back(s);
    }
    const std::vector<double> mass(n, m), inertia(n, J);
    return spectral_max_frequency(springs, mass, inertia, {});
  };
  // 4^8: the Lanczos vectors and coefficients scale exactly; only the tridiagonal eigensolver
  // (which normalises by its largest entry) may differ in the last bits, which is why the
  // kernel rounds its ratio to the element bound (kernel/simulation_time_step.cpp).
  const auto soft = chain(kStiffness), stiff = chain(65536.0 * kStiffness);
  EXPECT_EQ(soft.iterations, stiff.iterations);
  EXPECT_NEAR(stiff.omega / (256.0 * soft.omega), 1.0, 1e-13);
}

TEST(SpectralEstimate, BondedPairWithRotationMatchesTwoBodyOscillator) {
  const double m = sphere_mass(), J = 0.4 * m * kRadius * kRadius;
  for (double kt_ratio : {0.1, 1.0}) {
    LinearInteraction s;
    s.i = 0;
    s.j = 1;
    s.normal = Vec3(1, 1, 0).normalized();
    s.arm_i = s.arm_j = kRadius;
    s.k_n = kStiffness;
    s.k_T = kt_ratio * kStiffness;
    const std::vector<double> mass(2, m), inertia(2, J);
    const auto e = spectral_max_frequency({&s, 1}, mass, inertia, {});
    const double exact = interaction_frequency(s.k_n, s.k_T, m, J, kRadius, m, J, kRadius);
    EXPECT_NEAR(e.omega / exact, 1.0, kAtMost) << kt_ratio;
  }
}

// Held at either end, and with a spring between two held bodies beside it that must not count.
TEST(SpectralEstimate, FixedBodyActsAsGround) {
  const double m = sphere_mass(), J = 0.4 * m * kRadius * kRadius;
  for (const bool held_first : {false, true}) {
    LinearInteraction s;
    s.i = 0;
    s.j = 1;
    s.arm_i = s.arm_j = kRadius;
    s.k_n = kStiffness;
    s.k_T = kStiffness;
    LinearInteraction between_held = s;
    between_held.i = held_first ? 0 : 1;
    between_held.j = 2;
    between_held.k_n = between_held.k_T = 1e3 * kStiffness;
    const std::vector<LinearInteraction> springs{s, between_held};
    const std::vector<double> mass(3, m), inertia(3, J);
    const std::vector<unsigned char> fixed{held_first, !held_first, 1};
    const auto e = spectral_max_frequency(springs, mass, inertia, fixed);
    // Against ground the tangential mode, rotation included, is the highest: k_T (1/m + r^2/J).
    EXPECT_NEAR(e.omega / interaction_frequency(0.0, kStiffness, m, J, kRadius, 0, 0, 0), 1.0,
                kAtMost)
        << held_first;
  }
}

namespace {

// An n^3 simple-cubic system of springs of random stiffness, with rolling springs on one
// axis, its bottom layer (z = 0) held and its x = 0 face sprung to ground.
struct SpringLattice {
  std::vector<LinearInteraction> springs;
  std::vector<double> mass, inertia;
  std::vector<unsigned char> fixed;
};

// Calls spring(s, x, axis) for each axis neighbour pair of an n^3 simple-cubic lattice of
// spheres of radius kRadius, s holding the pair, its normal and its levers.
template <class Spring>
void for_each_lattice_pair(int n, Spring spring) {
  auto index = [n](int x, int y, int z) { return (x * n + y) * n + z; };
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z)
        for (int axis = 0; axis < 3; ++axis) {
          Vec3 next(x, y, z);
          next[axis] += 1;
          if (next[axis] >= n) continue;
          LinearInteraction s;
          s.i = index(x, y, z);
          s.j = index(int(next.x()), int(next.y()), int(next.z()));
          s.normal = Vec3::Unit(axis);
          s.arm_i = s.arm_j = kRadius;
          spring(s, x, axis);
        }
}

SpringLattice spring_lattice(int n) {
  const double m = sphere_mass(), J = 0.4 * m * kRadius * kRadius;
  auto index = [n](int x, int y, int z) { return (x * n + y) * n + z; };
  SpringLattice l;
  std::uint64_t state = 11;
  for_each_lattice_pair(n, [&](LinearInteraction s, int x, int axis) {
    s.k_n = kStiffness * (1.0 + unit_interval(splitmix64(state)));
    state += 0x9e3779b97f4a7c15ULL;
    s.k_T = 0.4 * s.k_n;
    s.k_roll = axis == 2 ? 0.1 * s.k_T * kRadius * kRadius : 0.0;
    l.springs.push_back(s);
    if (x > 0) return;
    s.j = -1;
    s.normal = -Vec3::UnitX();
    l.springs.push_back(s);
  });
  l.mass.assign(n * n * n, m);
  l.inertia.assign(n * n * n, J);
  l.fixed.assign(n * n * n, 0);
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y) l.fixed[index(x, y, 0)] = 1;
  return l;
}

void expect_same_bits(const std::vector<SpectralEstimate>& e) {
  for (std::size_t k = 1; k < e.size(); ++k) {
    EXPECT_EQ(e[k].omega, e[0].omega) << "case " << k;
    EXPECT_EQ(e[k].ritz, e[0].ritz) << "case " << k;
    EXPECT_EQ(e[k].iterations, e[0].iterations) << "case " << k;
  }
}

}  // namespace

// Each body sums its springs in spring order and the dot products are serial, so the estimate
// has the same bits for any number of threads and a resumed run gets the step it had. (An
// OpenMP reduction in the dot products, tried at stop 48, moved the Ritz value by two units in
// the last place at three threads.) A held layer and springs to ground test the chunks' ends.
TEST(SpectralEstimate, SameBitsForAnyNumberOfThreads) {
  const SpringLattice l = spring_lattice(14);  // 2,744 bodies, 8,204 springs
  const int threads = omp_get_max_threads();
  std::vector<SpectralEstimate> e;
  for (const int t : {1, 2, 3, 5}) {
    omp_set_num_threads(t);
    e.push_back(spectral_max_frequency(l.springs, l.mass, l.inertia, l.fixed));
  }
  omp_set_num_threads(threads);
  expect_same_bits(e);
}

// The threshold decides only where the threads start. A system below the default (64 bodies,
// 160 springs) at threshold 0 goes on seven threads, with chunks of a few bodies, and gives
// the serial bits.
TEST(SpectralEstimate, SameBitsWhateverTheParallelThreshold) {
  const SpringLattice l = spring_lattice(4);
  ASSERT_LT(static_cast<long>(l.springs.size()), kDefaultParallelThreshold);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(7);
  SpectralOptions everywhere;
  everywhere.parallel_threshold = 0;
  std::vector<SpectralEstimate> e;
  e.push_back(spectral_max_frequency(l.springs, l.mass, l.inertia, l.fixed));
  e.push_back(spectral_max_frequency(l.springs, l.mass, l.inertia, l.fixed, everywhere));
  omp_set_num_threads(threads);
  EXPECT_GT(e[0].iterations, 3);
  expect_same_bits(e);
}

TEST(SpectralEstimate, RollingSpringStiffensTheRotation) {
  const double m = sphere_mass(), J = 0.4 * m * kRadius * kRadius;
  LinearInteraction s;
  s.i = 0;
  s.j = -1;
  s.k_roll = 50.0 * kStiffness * kRadius * kRadius;  // far above the other springs
  s.k_n = kStiffness;
  const std::vector<double> mass(1, m), inertia(1, J);
  const auto e = spectral_max_frequency({&s, 1}, mass, inertia, {});
  EXPECT_NEAR(e.omega / std::sqrt(s.k_roll / J), 1.0, kAtMost);
}

TEST(SpectralEstimate, RefusesBadOptions) {
  LinearInteraction s;
  s.j = -1;
  s.k_n = kStiffness;
  const std::vector<double> mass(1, sphere_mass()), inertia(1, 1e-12);
  SpectralOptions o;
  o.max_iterations = 2;
  EXPECT_THROW(spectral_max_frequency({&s, 1}, mass, inertia, {}, o), std::invalid_argument);
}

TEST(SpectralEstimate, BadOptionsNameTheField) {
  std::string error;
  SpectralOptions o;
  EXPECT_TRUE(o.IsValid(&error));
  o.max_iterations = 2;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("max_iterations"), std::string::npos) << error;
  o = {};
  o.tolerance = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("tolerance"), std::string::npos) << error;
  o = {};
  o.parallel_threshold = -1;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("parallel_threshold"), std::string::npos) << error;
}

namespace {

// A bonded simple-cubic lattice of n^3 spheres, every axis neighbour bonded, random velocities.
// With k_T -> 0 it is three families of independent chains along x, y and z.
// Spheres with x < held_layers are held.
Simulation make_lattice(int n, SimulationOptions o, int held_layers = 0) {
  Particles p;
  std::uint64_t state = 5;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z) {
        p.add(2.0 * kRadius * Vec3(x, y, z), kRadius, kDensity);
        p.fixed.back() = x < held_layers ? 1 : 0;
        for (int c = 0; c < 3; ++c) {
          p.velocity.back()[c] = 1e-3 * (unit_interval(splitmix64(state)) - 0.5);
          state += 0x9e3779b97f4a7c15ULL;
        }
      }
  o.domain = Eigen::AlignedBox3d(Vec3::Constant(-1.0), Vec3::Constant(1.0));
  Simulation s(std::move(p), o);
  auto index = [n](int x, int y, int z) { return (x * n + y) * n + z; };
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z) {
        if (x + 1 < n) s.add_bond(index(x, y, z), index(x + 1, y, z));
        if (y + 1 < n) s.add_bond(index(x, y, z), index(x, y + 1, z));
        if (z + 1 < n) s.add_bond(index(x, y, z), index(x, y, z + 1));
      }
  return s;
}

SimulationOptions lattice_options(TimeStepEstimate estimate) {
  SimulationOptions o;
  o.bond = {kStiffness, 1e-6 * kStiffness, 1e12, 1e12, 0.0};
  o.local_damping = 0.0;
  o.estimate = estimate;
  return o;
}

// Largest speed after `steps` at dt = factor x the spectral dt_cr; infinite if it blew up.
double lattice_speed_after(double factor, long steps) {
  auto probe = make_lattice(6, lattice_options(TimeStepEstimate::kSpectral));
  probe.step();
  auto o = lattice_options(TimeStepEstimate::kSpectral);
  o.fixed_time_step = factor * probe.critical_time_step();
  auto s = make_lattice(6, o);
  try {
    s.run(steps);
  } catch (const InstabilityError&) {
    return std::numeric_limits<double>::infinity();
  }
  double fastest = 0.0;
  for (const auto& v : s.particles().velocity) fastest = std::max(fastest, v.norm());
  return fastest;
}

}  // namespace

TEST(SpectralEstimate, LatticeMatchesItsChainsAndTheElementBoundIsAbove) {
  const int n = 6;
  const double exact = chain_frequency(n, kStiffness, sphere_mass());
  auto spectral = make_lattice(n, lattice_options(TimeStepEstimate::kSpectral));
  spectral.step();
  const double omega = 2.0 / spectral.critical_time_step();
  EXPECT_NEAR(omega / exact, 1.0, 2e-3) << spectral.spectral_estimate().iterations;
  auto element = make_lattice(n, lattice_options(TimeStepEstimate::kElement));
  element.step();
  EXPECT_GT(2.0 / element.critical_time_step(), omega);
}

// A held layer's own bonds are left out of the system (they have no mode), and holding
// spheres can only lower omega_max (Cauchy interlacing).
TEST(SpectralEstimate, HeldLayerLeavesItsOwnPairsOutAndLowersTheTopMode) {
  auto held = make_lattice(6, lattice_options(TimeStepEstimate::kSpectral), 1);
  held.step();
  const auto& fixed = held.particles().fixed;
  int touching_held = 0;
  for (const auto& s : held.linear_interactions()) {
    ASSERT_FALSE(s.j >= 0 && fixed[s.i] && fixed[s.j]) << s.i << " " << s.j;
    touching_held += s.j >= 0 && (fixed[s.i] || fixed[s.j]);
  }
  EXPECT_GE(touching_held, 36);  // the bonds from the held layer into the block stay
  auto free = make_lattice(6, lattice_options(TimeStepEstimate::kSpectral));
  free.step();
  EXPECT_LE(held.spectral_estimate().omega, free.spectral_estimate().omega * (1.0 + kAtMost));
}

// The step the estimate gives is the stability limit itself: a little below it the lattice
// keeps its kinetic energy, a little above it the highest chain mode grows without bound.
TEST(SpectralEstimate, ItsStepIsTheStabilityLimit) {
  EXPECT_LT(lattice_speed_after(0.97, 20000), 1e-2);  // started below 1e-3 m/s
  EXPECT_GT(lattice_speed_after(1.05, 20000), 1.0);
}

// With an interval the Lanczos runs at every k-th neighbour build, and between them the last
// ratio is applied to each build's element bound: on a lattice whose ratio does not change
// the steps are those of an estimate at every build.
TEST(SpectralEstimate, IntervalReusesTheRatioBetweenEstimates) {
  auto o = lattice_options(TimeStepEstimate::kSpectral);
  o.always_rebuild = true;  // a build at every step
  auto every = make_lattice(6, o);
  o.spectral_interval = 5;
  auto fifth = make_lattice(6, o);
  every.run(23);
  fifth.run(23);
  EXPECT_EQ(every.spectral_record().estimates, every.rebuilds());
  EXPECT_EQ(fifth.spectral_record().estimates, (fifth.rebuilds() + 4) / 5);
  EXPECT_EQ(fifth.spectral_record().ratio_min, every.spectral_record().ratio_max);
  EXPECT_EQ(fifth.time(), every.time());
  EXPECT_EQ(fifth.particles().position, every.particles().position);
}

// The reused ratio and the builds since the estimate are state: a lattice restored from a
// checkpoint inside an interval makes its next estimate at the same build as the one saved.
TEST(SpectralEstimate, IntervalKeepsItsPlaceAcrossACheckpoint) {
  auto o = lattice_options(TimeStepEstimate::kSpectral);
  o.always_rebuild = true;
  o.spectral_interval = 5;
  auto saved = make_lattice(6, o);
  saved.run(7);  // estimates at builds 1 and 6
  const auto path = ts::scratch("spectral-interval") / "state.h5";
  rockdem::io::write_checkpoint(path.string(), [&](StateVisitor& v) { saved.visit_state(v); });
  auto restored = make_lattice(6, o);
  rockdem::io::read_checkpoint(path.string(), [&](StateVisitor& v) { restored.visit_state(v); });
  const long before = saved.spectral_record().estimates;
  saved.run(8);
  restored.run(8);
  EXPECT_EQ(saved.spectral_record().estimates - before, 1);  // at build 11
  EXPECT_EQ(restored.spectral_record().estimates, 1);
  EXPECT_EQ(restored.particles().position, saved.particles().position);
}

TEST(SpectralEstimate, BadIntervalNamesTheField) {
  SimulationOptions o = lattice_options(TimeStepEstimate::kSpectral);
  std::string error;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.spectral_interval = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("spectral_interval"), std::string::npos) << error;
}

TEST(SpectralEstimate, NegativeParallelThresholdNamesTheField) {
  SimulationOptions o = lattice_options(TimeStepEstimate::kSpectral);
  std::string error;
  o.parallel_threshold = 0;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.parallel_threshold = -1;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("parallel_threshold"), std::string::npos) << error;
}

namespace {

// An n^3 simple-cubic lattice of bonded springs (k_T = 0.3 k_n, levers of one radius) with its
// middle sphere pressed against a tool 30 times stiffer than k_n: a stiff mode localised on one
// sphere, about sqrt(33) sqrt(k_n/m) against the lattice's top of about 2 sqrt(3 k_n/m).
SpringLattice lattice_against_a_stiff_tool(int n) {
  const double m = sphere_mass(), J = 0.4 * m * kRadius * kRadius;
  auto index = [n](int x, int y, int z) { return (x * n + y) * n + z; };
  SpringLattice l;
  for_each_lattice_pair(n, [&](LinearInteraction s, int, int) {
    s.k_n = kStiffness;
    s.k_T = 0.3 * kStiffness;
    l.springs.push_back(s);
  });
  LinearInteraction tool;
  tool.i = index(n / 2, n / 2, n / 2);
  tool.normal = Vec3(1, 2, 2) / 3.0;
  tool.arm_i = kRadius;
  tool.k_n = 30.0 * kStiffness;
  tool.k_T = 0.3 * tool.k_n;
  l.springs.push_back(tool);
  l.mass.assign(n * n * n, m);
  l.inertia.assign(n * n * n, J);
  l.fixed.assign(n * n * n, 0);
  return l;
}

// The largest eigenvalue of M^-1 K for the springs, assembled dense (small systems only).
double dense_max_eigenvalue(const SpringLattice& l) {
  const auto n = static_cast<Eigen::Index>(l.mass.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6 * n, 6 * n);
  for (const auto& s : l.springs) {
    // The contact point's relative displacement d = B q, q the pair's 12 (or 6) coordinates.
    const auto skew = [](const Vec3& a) {
      Eigen::Matrix3d m;
      m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
      return m;
    };
    const Eigen::Matrix3d project = s.normal * s.normal.transpose();
    const Eigen::Matrix3d springs =
        s.k_n * project + s.k_T * (Eigen::Matrix3d::Identity() - project);
    // d = u_j - u_i - (arm_i theta_i + arm_j theta_j) x n = u_j - u_i + n x (arm theta)
    std::vector<std::pair<Eigen::Index, Eigen::Matrix3d>> blocks;
    blocks.push_back({6 * s.i, -Eigen::Matrix3d::Identity()});
    blocks.push_back({6 * s.i + 3, s.arm_i * skew(s.normal)});
    if (s.j >= 0) {
      blocks.push_back({6 * s.j, Eigen::Matrix3d::Identity()});
      blocks.push_back({6 * s.j + 3, s.arm_j * skew(s.normal)});
    }
    for (const auto& [a, Ba] : blocks)
      for (const auto& [b, Bb] : blocks) K.block<3, 3>(a, b) += Ba.transpose() * springs * Bb;
  }
  Eigen::VectorXd inv_sqrt(6 * n);
  for (Eigen::Index a = 0; a < n; ++a) {
    inv_sqrt.segment<3>(6 * a).setConstant(1.0 / std::sqrt(l.mass[a]));
    inv_sqrt.segment<3>(6 * a + 3).setConstant(1.0 / std::sqrt(l.inertia[a]));
  }
  const Eigen::MatrixXd A = inv_sqrt.asDiagonal() * K * inv_sqrt.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

}  // namespace

// A few Lanczos steps from a random start may miss a mode that lives on one sphere: the start
// holds little of it. The estimate must find it all the same: on a small lattice against the
// dense eigenvalue, on a large one against the stiff sphere's own Rayleigh quotient (its
// diagonal entry along the tool's normal, which no eigenvalue lies below the top of).
TEST(SpectralEstimate, FindsAStiffModeLocalisedOnOneSphere) {
  const SpringLattice small = lattice_against_a_stiff_tool(5);
  const double exact = std::sqrt(dense_max_eigenvalue(small));
  const auto e = spectral_max_frequency(small.springs, small.mass, small.inertia, small.fixed);
  EXPECT_GE(e.omega, exact * (1.0 - 1e-9)) << e.iterations;
  EXPECT_LE(e.omega, exact * (1.0 + kAtMost)) << e.iterations;
  const double m = sphere_mass();
  EXPECT_GT(exact, 5.5 * std::sqrt(kStiffness / m));  // the localised mode, not the lattice's
  for (int n : {12, 24}) {
    const SpringLattice large = lattice_against_a_stiff_tool(n);
    // Along the tool's normal the sphere has the tool's spring, k_n from the bonds along each
    // axis in proportion to the normal's share of it, and k_T from the others.
    const Vec3 normal = Vec3(1, 2, 2) / 3.0;
    double diagonal = 30.0 * kStiffness;
    for (int axis = 0; axis < 3; ++axis)
      diagonal += 2.0 * normal[axis] * normal[axis] * kStiffness +
                  2.0 * (1.0 - normal[axis] * normal[axis]) * 0.3 * kStiffness;
    const double rayleigh = std::sqrt(diagonal / m);
    const auto big = spectral_max_frequency(large.springs, large.mass, large.inertia, large.fixed);
    EXPECT_GE(big.omega, rayleigh) << n << " spheres a side, " << big.iterations << " iterations";
  }
}
