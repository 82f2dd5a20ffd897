// Critical time step (eqs. 9-10) and the stability limit of the central-difference scheme.
#include <gtest/gtest.h>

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
  for (int i = 0; i + 1 < n; ++i) springs.push_back({i, i + 1, k, 0.0});
  std::vector<double> mass(n, m), inertia(n, 0.4 * m * r * r), radius(n, r);
  const double exact = 2.0 * std::sqrt(k / m) * std::sin(std::numbers::pi * (n - 1) / (2.0 * n));
  const double element =
      estimate_max_frequency(springs, mass, inertia, radius, TimeStepEstimate::kElement);
  const double pair =
      estimate_max_frequency(springs, mass, inertia, radius, TimeStepEstimate::kPair);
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

// A free bonded pair excited in one mode, stepped with dt = factor x dt_cr. Returns the largest
// bond stretch or shear seen; throws InstabilityError if the run blows up.
double run_pair(double factor, double kt_ratio, const Vec3& kick, long steps,
                double local_damping = 0.0) {
  const double r = 1e-3, k = 1e6;
  Particles p;
  p.add(Vec3::Zero(), r, 2500.0);
  p.add(Vec3(2 * r, 0, 0), r, 2500.0);
  p.velocity[1] = kick;
  SimulationOptions o;
  o.bond = {k, kt_ratio * k, 1e12, 1e12, 0.0};
  o.local_damping = local_damping;
  o.domain = Eigen::AlignedBox3d(Vec3::Constant(-0.1), Vec3::Constant(0.1));
  // Measure dt_cr with a first simulation, then run with the fixed step.
  Simulation probe(p, o);
  probe.add_bond(0, 1);
  probe.step();
  o.fixed_time_step = factor * probe.critical_time_step();
  Simulation s(std::move(p), o);
  s.add_bond(0, 1);
  double worst = 0.0;  // the bond's own coordinates: stretch and shear
  for (long n = 0; n < steps; ++n) {
    s.step();
    const double stretch = (s.particles().position[1] - s.particles().position[0]).norm() - 2 * r;
    worst = std::max({worst, std::abs(stretch), s.bonds().shear[0].norm()});
  }
  return worst;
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
