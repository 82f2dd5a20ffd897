// Critical time step (eqs. 9-10) and the stability limit of the central-difference scheme.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "kernel/simulation.hpp"
#include "kernel/time_step.hpp"

using namespace rockdem::kernel;

TEST(TimeStep, PairFrequencyMatchesTwoBodyOscillator) {
  const double k = 2e6, m = 1e-5, J = 0.4 * m * 1e-6, r = 1e-3;
  // Normal mode: reduced mass m/2. Tangential mode, rotation included: 1/m + r^2/J per body.
  EXPECT_NEAR(interaction_frequency(k, 0.1 * k, m, J, r, m, J, r), std::sqrt(2 * k / m), 1e-9);
  EXPECT_NEAR(interaction_frequency(k, k, m, J, r, m, J, r), std::sqrt(7 * k / m), 1e-9);
  // A wall is a body of infinite mass.
  EXPECT_NEAR(interaction_frequency(k, 0.0, m, J, r, 0.0, 0.0, 0.0), std::sqrt(k / m), 1e-9);
}

TEST(TimeStep, ElementEstimateBoundsAChainPairEstimateDoesNot) {
  // Free chain of N equal masses and springs: omega_max -> 2 sqrt(k/m) as N grows.
  const int n = 200;
  const double k = 1e6, m = 1e-5, r = 1e-3;
  std::vector<InteractionStiffness> springs;
  for (int i = 0; i + 1 < n; ++i) springs.push_back({i, i + 1, k, 0.0, r, r});
  std::vector<double> mass(n, m), inertia(n, 0.4 * m * r * r);
  const double exact = 2.0 * std::sqrt(k / m) * std::sin(std::numbers::pi * (n - 1) / (2.0 * n));
  const double element = estimate_max_frequency(springs, mass, inertia, TimeStepEstimate::kElement);
  const double pair = estimate_max_frequency(springs, mass, inertia, TimeStepEstimate::kPair);
  EXPECT_GE(element, exact);
  EXPECT_LT(element, 1.001 * 2.0 * std::sqrt(k / m));  // and tight
  EXPECT_LT(pair, 0.75 * exact);                       // the literal estimate is unsafe here
}

TEST(TimeStep, ViscousDampingShortensTheLimit) {
  EXPECT_DOUBLE_EQ(critical_time_step(1000.0, 0.0), 2e-3);
  EXPECT_LT(critical_time_step(1000.0, 0.2), 2e-3);
  EXPECT_DOUBLE_EQ(critical_time_step(1000.0, 0.0, 0.7), 2e-3 / std::sqrt(1.7));
}

namespace {

constexpr double kPairRadius = 1e-3, kPairStiffness = 1e6, kPairDensity = 2500.0;

// A free pair, bonded across a gap of gap_ratio x r, particle 1 launched with `kick`.
struct FreePair {
  Particles spheres;
  SimulationOptions options;
  double rest;
};

FreePair free_pair(double kt_ratio, const Vec3& kick, double local_damping, double gap_ratio) {
  const double r = kPairRadius;
  FreePair f;
  f.rest = (2.0 + gap_ratio) * r;
  f.spheres.add(Vec3::Zero(), r, kPairDensity);
  f.spheres.add(Vec3(f.rest, 0, 0), r, kPairDensity);
  f.spheres.velocity[1] = kick;
  f.options.bond = {kPairStiffness, kt_ratio * kPairStiffness, 1e12, 1e12, 0.0};
  f.options.local_damping = local_damping;
  f.options.domain = Eigen::AlignedBox3d(Vec3::Constant(-0.1), Vec3::Constant(0.1));
  return f;
}

// dt_cr of the pair as the simulation estimates it [s].
double estimated_critical_step(const FreePair& f) {
  Simulation probe(f.spheres, f.options);
  probe.add_bond(0, 1);
  probe.step();
  return probe.critical_time_step();
}

// Steps the pair with a fixed dt; returns the largest bond stretch or shear seen, or throws
// InstabilityError if the run blows up.
double run_pair_with_step(FreePair f, double dt, long steps) {
  f.options.fixed_time_step = dt;
  Simulation s(std::move(f.spheres), f.options);
  s.add_bond(0, 1);
  double worst = 0.0;  // the bond's own coordinates: stretch and shear
  for (long n = 0; n < steps; ++n) {
    s.step();
    const double stretch = (s.particles().position[1] - s.particles().position[0]).norm() - f.rest;
    worst = std::max({worst, std::abs(stretch), s.bonds().shear[0].norm()});
  }
  return worst;
}

// A free bonded pair excited in one mode, stepped with dt = factor x dt_cr. Returns the largest
// bond stretch or shear seen; throws InstabilityError if the run blows up.
double run_pair(double factor, double kt_ratio, const Vec3& kick, long steps,
                double local_damping = 0.0, double gap_ratio = 0.0) {
  const FreePair f = free_pair(kt_ratio, kick, local_damping, gap_ratio);
  return run_pair_with_step(f, factor * estimated_critical_step(f), steps);
}

}  // namespace

TEST(TimeStep, JustBelowCriticalStaysBoundedNormalMode) {
  const double amplitude = run_pair(0.98, 0.1, Vec3(1e-3, 0, 0), 20000);
  EXPECT_LT(amplitude, 1e-6);  // v / omega is ~2e-8 m; leapfrog inflates it near the limit
}

TEST(TimeStep, AboveCriticalDivergesAndIsDetectedNormalMode) {
  try {
    run_pair(1.05, 0.1, Vec3(1e-3, 0, 0), 20000);
    FAIL() << "a step above the critical one must diverge";
  } catch (const InstabilityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("exceeds the critical step"), std::string::npos) << m;
    EXPECT_NE(m.find("particle"), std::string::npos) << m;
  }
}

TEST(TimeStep, TangentialModeWithRotationHasTheSameLimit) {
  EXPECT_LT(run_pair(0.98, 1.0, Vec3(0, 1e-3, 0), 20000), 1e-6);
  EXPECT_THROW(run_pair(1.05, 1.0, Vec3(0, 1e-3, 0), 20000), InstabilityError);
}

// Cundall local damping lowers the limit (kernel/time_step.hpp): a step just below the damped
// estimate rings down for every stiffness ratio. For alpha = 0.7 and 0.9 a step 5 % above it
// diverges although it is well below the undamped limit (0.77 and 0.73 of it), so the estimate
// is tight there; for alpha = 0.3 this pair diverges only 10-15 % above it (conservative).
// Before the estimate knew of local damping, safety 0.8 with alpha = 0.7 was unstable here.
TEST(TimeStep, LocalDampingLimitHoldsForEveryStiffnessRatio) {
  for (double alpha : {0.3, 0.7, 0.9})
    for (double kt : {0.01, 0.2, 1.0}) {
      const Vec3 kick(1e-3, 1e-3, 0);  // both modes; the free amplitude is ~2e-9 m
      auto grows = [&](double factor) {
        try {
          return run_pair(factor, kt, kick, 20000, alpha) > 1e-6;
        } catch (const InstabilityError&) {
          return true;
        }
      };
      EXPECT_FALSE(grows(0.98)) << alpha << " " << kt;
      if (alpha >= 0.7) {
        EXPECT_TRUE(grows(1.05)) << alpha << " " << kt;
      }
    }
}

// A pair bonded across a gap of 0.8 r shears at a lever of 1.4 r: with k_T/k_n = 0.6 its
// tangential frequency is sqrt(11.8 / 7) = 1.30 times what a lever of one radius gives, and that
// mode, not the normal one, sets the limit. The estimate is the closed form, a step just below
// it rings, and the step a radius-lever bound allows (0.9 of its limit) diverges.
TEST(TimeStep, BondAcrossAGapShearsAtItsContactLever) {
  const double gap = 0.8, kt = 0.6, r = kPairRadius;
  const Vec3 kick(0, 1e-3, 0);  // the tangential mode
  const FreePair f = free_pair(kt, kick, 0.0, gap);
  const double m = f.spheres.mass[0], J = f.spheres.inertia[0];
  const double lever = 0.5 * f.rest;
  const double exact = std::sqrt(kt * kPairStiffness * (2.0 / m + 2.0 * lever * lever / J));
  EXPECT_NEAR(estimated_critical_step(f), 2.0 / exact, 1e-9 * 2.0 / exact);
  EXPECT_LT(run_pair(0.98, kt, kick, 20000, 0.0, gap), 1e-6);
  EXPECT_THROW(run_pair(1.05, kt, kick, 20000, 0.0, gap), InstabilityError);
  const double radius_lever =
      interaction_frequency(kPairStiffness, kt * kPairStiffness, m, J, r, m, J, r);
  EXPECT_NEAR(exact / radius_lever, 1.30, 0.005);
  EXPECT_THROW(run_pair_with_step(f, 0.9 * 2.0 / radius_lever, 20000), InstabilityError);
}

// The tangential modes with a rolling spring: interaction_frequency against the largest
// eigenvalue of the pair's 4 x 4 generalised problem (one tangential direction: u_i, theta_i,
// u_j, theta_j), for unequal spheres, where the shear and rolling springs couple.
TEST(TimeStep, RollingSpringEntersTheTangentialModes) {
  const double k_n = 1e6, k_T = 7e5, mi = 2e-5, mj = 6e-6, Ji = 0.4 * mi * 1.4e-6,
               Jj = 0.4 * mj * 0.5e-6, ai = 1.3e-3, aj = 0.8e-3, k_roll = 0.4;
  Eigen::Vector4d b(-1.0, -ai, 1.0, -aj), c(0.0, 1.0, 0.0, -1.0);
  const Eigen::Matrix4d K = k_T * b * b.transpose() + k_roll * c * c.transpose();
  const Eigen::Vector4d inv_sqrt_m(1 / std::sqrt(mi), 1 / std::sqrt(Ji), 1 / std::sqrt(mj),
                                   1 / std::sqrt(Jj));
  const Eigen::Matrix4d A = inv_sqrt_m.asDiagonal() * K * inv_sqrt_m.asDiagonal();
  const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(A).eigenvalues().maxCoeff();
  const double normal = k_n * (1 / mi + 1 / mj);
  ASSERT_GT(lambda, normal);  // the tangential modes set the frequency here
  EXPECT_NEAR(interaction_frequency(k_n, k_T, mi, Ji, ai, mj, Jj, aj, k_roll), std::sqrt(lambda),
              1e-9 * std::sqrt(lambda));
  // Without the rolling spring it is the shear spring's mode alone.
  const double shear = k_T * (1 / mi + 1 / mj + ai * ai / Ji + aj * aj / Jj);
  EXPECT_NEAR(interaction_frequency(k_n, k_T, mi, Ji, ai, mj, Jj, aj), std::sqrt(shear),
              1e-9 * std::sqrt(shear));
  EXPECT_GT(lambda, 1.01 * shear);  // the rolling spring matters at these numbers
}
