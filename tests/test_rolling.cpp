// Rolling resistance (the opt-in model option): the pure law against its closed form, and a
// two-sphere case through the kernel.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/law_rolling_resistance.hpp"
#include "kernel/simulation.hpp"

using namespace rockdem::kernel;

namespace {
constexpr double kR = 1e-3, kKt = 4e5;
const Vec3 kNormal(1, 0, 0);
}  // namespace

TEST(Rolling, ElasticMomentIsStiffnessTimesRelativeRollingAngle) {
  const RollingParams p{kKt, 0.5};
  Vec3 moment = Vec3::Zero();
  const double dt = 1e-6, w = 2.0;  // i rolls about y at 2 rad/s, j at rest
  for (int step = 0; step < 10; ++step)
    rolling_resistance(p, kNormal, Vec3(0, w, 0), Vec3::Zero(), kR, kR, 100.0, moment, dt);
  const double k_r = kKt * 0.25 * kR * kR;  // R* = r/2
  EXPECT_NEAR(moment.y(), -k_r * w * 10 * dt, 1e-12 * k_r);
  EXPECT_NEAR(moment.x(), 0.0, 1e-20);
}

TEST(Rolling, TwistAboutTheNormalIsNotResisted) {
  const RollingParams p{kKt, 0.5};
  Vec3 moment = Vec3::Zero();
  rolling_resistance(p, kNormal, Vec3(5, 0, 0), Vec3(-5, 0, 0), kR, kR, 100.0, moment, 1e-6);
  EXPECT_EQ(moment.norm(), 0.0);
}

TEST(Rolling, MomentIsCappedAtMuRTimesRStarTimesNormalForce) {
  const RollingParams p{kKt, 0.2};
  Vec3 moment = Vec3::Zero();
  const double normal_force = 30.0, limit = 0.2 * 0.5 * kR * normal_force;
  double dissipated = 0.0;
  for (int step = 0; step < 100000; ++step)
    dissipated += rolling_resistance(p, kNormal, Vec3(0, 0, 3.0), Vec3::Zero(), kR, kR,
                                     normal_force, moment, 1e-6);
  EXPECT_NEAR(moment.norm(), limit, 1e-12);
  EXPECT_LT(moment.z(), 0.0);
  // Plastic work: the limit moment times the rolling angle beyond the elastic one.
  const double k_r = kKt * 0.25 * kR * kR;
  EXPECT_NEAR(dissipated, limit * (3.0 * 0.1 - limit / k_r), 1e-6 * limit);
  // Without compression there is no resistance.
  rolling_resistance(p, kNormal, Vec3(0, 0, 3.0), Vec3::Zero(), kR, kR, 0.0, moment, 1e-6);
  EXPECT_EQ(moment.norm(), 0.0);
}

TEST(Rolling, StoredMomentFollowsTheContactPlane) {
  const RollingParams p{kKt, 1.0};
  Vec3 moment(0, 1e-4, 0);
  const Vec3 tilted = Vec3(1, 0.1, 0).normalized();
  rolling_resistance(p, tilted, Vec3::Zero(), Vec3::Zero(), kR, kR, 1e3, moment, 1e-6);
  EXPECT_NEAR(moment.dot(tilted), 0.0, 1e-18);
  EXPECT_NEAR(moment.norm(), 1e-4, 1e-16);
}

// Two pressed, unbonded spheres, the first spinning about y: the kernel adds the rolling
// moment to the contact torques, equal and opposite, on top of the tangential spring's.
TEST(Rolling, KernelAppliesEqualAndOppositeMoments) {
  Vec3 torque[2][2];
  double dt = 0.0;
  for (int k = 0; k < 2; ++k) {
    Particles p;
    p.add(Vec3::Zero(), kR, 2500.0);
    p.add(Vec3(2 * kR - 1e-6, 0, 0), kR, 2500.0);
    p.fixed = {1, 1};
    p.angular_velocity[0] = Vec3(0, 1.0, 0);
    SimulationOptions o;
    o.bond = {1e6, kKt, 50.0, 50.0, 0.0};
    o.local_damping = 0.0;
    o.rolling_friction = k == 0 ? 0.0 : 0.3;
    Simulation s(std::move(p), o);
    s.step();
    dt = s.time_step();
    torque[k][0] = s.particles().torque[0];
    torque[k][1] = s.particles().torque[1];
  }
  const double k_r = kKt * 0.25 * kR * kR;
  const Vec3 expected(0, -k_r * 1.0 * dt, 0);
  EXPECT_NEAR((torque[1][0] - torque[0][0] - expected).norm(), 0.0, 1e-9 * expected.norm());
  EXPECT_NEAR((torque[1][1] - torque[0][1] + expected).norm(), 0.0, 1e-9 * expected.norm());
}
