// Two-particle analytic cases for the bond and contact laws, driven through the full kernel.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/simulation.hpp"

using namespace rockdem::kernel;

namespace {

constexpr double kRadius = 1e-3, kDensity = 2500.0;
constexpr double kKn = 1e6, kKt = 4e5, kRn = 50.0, kRt = 40.0;

SimulationOptions options() {
  SimulationOptions o;
  o.bond = {kKn, kKt, kRn, kRt, 0.0};
  o.friction = 0.5;
  o.local_damping = 0.0;
  o.viscous_damping = 0.0;
  return o;
}

// Two touching spheres on the x axis; both held, so a test prescribes their motion exactly.
Simulation held_pair(bool bonded, double overlap = 0.0) {
  Particles p;
  p.add(Vec3::Zero(), kRadius, kDensity);
  p.add(Vec3(2 * kRadius - overlap, 0, 0), kRadius, kDensity);
  p.fixed = {1, 1};
  Simulation s(std::move(p), options());
  if (bonded) s.add_bond(0, 1);
  return s;
}

// Moves particle 1 by `velocity` for one step: the kernel sees that velocity, so the bond's
// incremental shear integrates exactly the prescribed displacement.
void drive(Simulation& s, const Vec3& velocity) {
  s.particles().velocity[1] = velocity;
  s.step();
  s.particles().position[1] += velocity * s.time_step();
}

}  // namespace

TEST(TwoParticle, BondStretchedBreaksInTensionAtRn) {
  Simulation s = held_pair(true);
  const Vec3 v(0.01, 0, 0);
  double last_force = 0.0;
  while (s.breaks().empty()) {
    const double u = (s.particles().position[1] - s.particles().position[0]).norm() - 2 * kRadius;
    drive(s, v);
    if (!s.breaks().empty()) break;
    last_force = s.particles().force[0].x();
    EXPECT_NEAR(last_force, kKn * u, 1e-9 * kRn);  // eq. 12: F_n = k_n u_n, pulling 0 to 1
    ASSERT_LT(s.steps(), 1000000);
  }
  EXPECT_EQ(s.breaks()[0].type, BondFailure::kTensile);
  EXPECT_LE(last_force, kRn);
  EXPECT_GT(last_force, kRn - kKn * v.x() * s.time_step() * 1.01);
  EXPECT_EQ(s.intact_bond_count(), 0);
  drive(s, v);  // broken and apart: no force at all
  EXPECT_EQ(s.particles().force[0].norm(), 0.0);
}

TEST(TwoParticle, BondShearedBreaksAtRt) {
  // Particle 1 orbits particle 0 at constant distance: pure tangential relative motion, so
  // u_n = 0 and |u_T| is the arc length travelled.
  Simulation s = held_pair(true);
  const double rate = 2.0, d = 2 * kRadius;
  double angle = 0.0, arc = 0.0;
  while (s.breaks().empty()) {
    auto& p = s.particles();
    p.velocity[1] = d * rate * Vec3(-std::sin(angle), std::cos(angle), 0);
    s.step();
    if (!s.breaks().empty()) break;
    arc += d * rate * s.time_step();
    angle += rate * s.time_step();
    p.position[1] = d * Vec3(std::cos(angle), std::sin(angle), 0);
    const Vec3 f = p.force[0];
    EXPECT_NEAR(f.norm(), kKt * arc, 1e-9 * kRt);  // eq. 13, and F_n = 0
    ASSERT_LT(s.steps(), 1000000);
  }
  EXPECT_EQ(s.breaks()[0].type, BondFailure::kShear);
  EXPECT_NEAR(kKt * arc, kRt, kKt * d * rate * s.time_step() * 1.01);
}

TEST(TwoParticle, RotationShearsTheBond) {
  Simulation s = held_pair(true);
  const double w = 5.0;  // particle 0 spins about z; its contact point moves along +y
  s.particles().angular_velocity[0] = Vec3(0, 0, w);
  s.run(100);
  const double arm = kRadius;  // equal spheres: the contact point is half-way
  const double shear = arm * w * s.time();
  const Vec3 f = s.particles().force[0];
  // Relative velocity of 1's contact point with respect to 0's is -arm w y, so u_T = -arm w t y
  // and the spring pulls 0 along -y, the way its surface is moving away from.
  EXPECT_NEAR(f.y(), -kKt * shear, 1e-6 * std::abs(kKt * shear));
  EXPECT_NEAR(s.particles().torque[0].z(), -arm * kKt * shear, 1e-6 * arm * kKt * shear);
  EXPECT_NEAR(s.particles().torque[1].z(), -arm * kKt * shear, 1e-6 * arm * kKt * shear);
}

TEST(TwoParticle, CoulombSlipAfterDebonding) {
  const double overlap = 1e-6, mu = 0.5;
  Simulation s = held_pair(false, overlap);
  const Vec3 v(0, 0, 0.001);
  double z = 0.0;
  bool slid = false;
  // Far enough to slide (from k_T z = mu F_n, z = 1.25 um), not so far that the tangential
  // offset parts the spheres (z^2 / 4r = overlap at z = 63 um).
  while (z < 4e-5) {
    drive(s, v);
    z += v.z() * s.time_step();
    const auto& p = s.particles();
    // The force was computed before this step's move: use the geometry of that moment.
    const Vec3 then = p.position[1] - v * s.time_step() - p.position[0];
    const Vec3 n = then.normalized();
    const double delta_then = 2 * kRadius - then.norm();
    const Vec3 f = p.force[0];
    const double normal = -f.dot(n);
    const double tangential = (f + normal * n).norm();
    EXPECT_NEAR(normal, kKn * delta_then, 1e-6 * kKn * overlap);
    if (kKt * z < mu * normal * 0.999) {
      EXPECT_NEAR(tangential, kKt * z, 2e-3 * kKt * z);
    } else if (kKt * z > mu * normal * 1.001) {
      EXPECT_NEAR(tangential, mu * normal, 1e-9 * normal);  // Coulomb: |F_T| = mu F_n
      slid = true;
    }
  }
  EXPECT_TRUE(slid);
}

TEST(TwoParticle, ContactIsCompressionOnly) {
  Simulation s = held_pair(false, 0.0);
  drive(s, Vec3(0.01, 0, 0));
  s.step();
  EXPECT_EQ(s.particles().force[0].norm(), 0.0);
}

namespace {

struct Oscillation {
  double period;
  double max_energy_error;
};

// Free bonded pair, particle 1 launched along the axis: undamped normal oscillation.
Oscillation oscillate(double speed, int periods) {
  Particles p;
  p.add(Vec3::Zero(), kRadius, kDensity);
  p.add(Vec3(2 * kRadius, 0, 0), kRadius, kDensity);
  p.velocity[1] = Vec3(speed, 0, 0);
  SimulationOptions o = options();
  o.bond.R_n = o.bond.R_T = 1e12;
  o.time_step_safety = 0.05;
  Simulation s(std::move(p), o);
  s.add_bond(0, 1);
  std::vector<double> crossings;
  double previous = 0.0, worst = 0.0, e0 = -1.0;
  while (crossings.size() < static_cast<std::size_t>(2 * periods + 1)) {
    // The step takes x(n), v(n-1/2) to x(n+1), v(n+1/2): energy at n uses the mean velocity.
    const double potential = s.bond_energy();
    const auto before = s.particles().velocity;
    s.step();
    double kinetic = 0.0;
    for (int k = 0; k < 2; ++k)
      kinetic += 0.5 * s.particles().mass[k] *
                 (0.5 * (before[k] + s.particles().velocity[k])).squaredNorm();
    const double e = kinetic + potential;
    if (e0 < 0.0) e0 = e;
    worst = std::max(worst, std::abs(e - e0) / e0);
    const double u = (s.particles().position[1] - s.particles().position[0]).norm() - 2 * kRadius;
    if ((previous < 0.0) != (u < 0.0) && s.steps() > 1) crossings.push_back(s.time());
    previous = u;
  }
  return {(crossings.back() - crossings.front()) / periods, worst};
}

}  // namespace

TEST(TwoParticle, OscillationPeriodAndEnergy) {
  const double m = kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double exact = 2.0 * std::numbers::pi * std::sqrt(0.5 * m / kKn);  // reduced mass m/2
  const Oscillation o = oscillate(0.01, 10);
  EXPECT_NEAR(o.period, exact, 2e-3 * exact);
  // Central difference conserves a shadow energy: an O((omega dt)^2) wobble, no drift.
  EXPECT_LT(o.max_energy_error, 5e-3);
}

namespace {

// Particle 1 orbits particle 0 at its current distance until the bond breaks; returns the
// last tangential and normal (compression positive) forces on 0 before the break.
std::pair<double, double> orbit_until_break(Simulation& s) {
  auto& p = s.particles();
  const double d = (p.position[1] - p.position[0]).norm(), rate = 2.0;
  double angle = 0.0, tangential = 0.0, normal = 0.0;
  while (s.breaks().empty()) {
    p.velocity[1] = d * rate * Vec3(-std::sin(angle), std::cos(angle), 0);
    s.step();
    if (!s.breaks().empty()) break;
    const Vec3 n = (p.position[1] - p.position[0]).normalized();
    const Vec3 f = p.force[0];
    normal = -f.dot(n);
    tangential = (f + normal * n).norm();
    angle += rate * s.time_step();
    p.position[1] = d * Vec3(std::cos(angle), std::sin(angle), 0);
    if (s.steps() > 1000000) break;
  }
  return {tangential, normal};
}

}  // namespace

// A bond made between overlapping spheres (rest length below r_i + r_j), compressed and then
// sheared to failure: once broken, the pair pushes from the bond's rest length, so the normal
// force carries on without a jump (a jump to k_n (r_i + r_j - d) would inject energy).
TEST(TwoParticle, BrokenOverlappingBondKeepsItsNormalForce) {
  const double overlap = 2e-5, squeeze = 5e-6;
  Simulation s = held_pair(true, overlap);
  s.particles().position[1].x() -= squeeze;
  const auto [tangential, normal] = orbit_until_break(s);
  ASSERT_EQ(s.breaks().size(), 1u);
  EXPECT_EQ(s.breaks()[0].type, BondFailure::kShear);
  EXPECT_NEAR(normal, kKn * squeeze, 1e-6 * kKn * squeeze);  // the bond pushed
  s.step();  // now a frictional contact, same distance
  const auto& p = s.particles();
  const Vec3 n = (p.position[1] - p.position[0]).normalized();
  const double after = -p.force[0].dot(n);
  EXPECT_NEAR(after, kKn * squeeze, 1e-6 * kKn * squeeze);
  EXPECT_LT(after, 0.5 * kKn * (overlap + squeeze));  // not the k_n (r_i + r_j - d) of a jump
}

namespace {

// A held bonded pair, touching, whose bond has the Mohr-Coulomb envelope of friction mu_b.
Simulation mohr_coulomb_pair(double mu_b) {
  Particles p;
  p.add(Vec3::Zero(), kRadius, kDensity);
  p.add(Vec3(2 * kRadius, 0, 0), kRadius, kDensity);
  p.fixed = {1, 1};
  SimulationOptions o = options();
  o.bond.shear_friction = mu_b;
  Simulation s(std::move(p), o);
  s.add_bond(0, 1);
  return s;
}

}  // namespace

// The opt-in Mohr-Coulomb bond: under a compressive normal force F_c the shear strength is
// R_T + mu_b F_c.
TEST(TwoParticle, MohrCoulombBondShearStrengthGrowsWithCompression) {
  for (double mu_b : {0.0, 0.8}) {
    Simulation s = mohr_coulomb_pair(mu_b);
    const double squeeze = 2e-5;  // F_c = k_n squeeze = 20 N
    s.particles().position[1].x() -= squeeze;
    const auto [tangential, normal] = orbit_until_break(s);
    ASSERT_EQ(s.breaks().size(), 1u);
    EXPECT_EQ(s.breaks()[0].type, BondFailure::kShear);
    EXPECT_NEAR(normal, kKn * squeeze, 1e-6 * kKn * squeeze);
    const double expected = kRt + mu_b * kKn * squeeze;
    EXPECT_LE(tangential, expected);
    EXPECT_NEAR(tangential, expected, 0.005 * expected) << "mu_b " << mu_b;
  }
}

// A bond sheared off while compressed carries on as a frictional contact already sliding: its
// tangential force continues at the Coulomb limit mu F_n, with no jump to zero (which would
// drop the pair's shear resistance at the moment the rock must carry the load on).
TEST(TwoParticle, ShearFailureUnderCompressionSlidesOnAtTheCoulombLimit) {
  const double squeeze = 3e-5;  // F_n = k_n squeeze = 30 N, mu F_n = 15 N < R_T = 40 N
  Simulation s = held_pair(true);
  s.particles().position[1].x() -= squeeze;
  orbit_until_break(s);
  ASSERT_EQ(s.breaks().size(), 1u);
  ASSERT_EQ(s.breaks()[0].type, BondFailure::kShear);
  // The step that broke it already acts through the contact, sliding.
  const auto& q = s.particles();
  const Vec3 n = (q.position[1] - q.position[0]).normalized();
  const double f_n = -q.force[0].dot(n);
  const double f_t = (q.force[0] + f_n * n).norm();
  EXPECT_NEAR(f_n, kKn * squeeze, 1e-6 * kKn * squeeze);
  EXPECT_NEAR(f_t, 0.5 * f_n, 1e-9 * f_n);  // mu = 0.5
  // And the next steps, still sliding.
  auto& moving = s.particles();
  const double d = (moving.position[1] - moving.position[0]).norm(), rate = 2.0;
  double angle = std::atan2(moving.position[1].y(), moving.position[1].x());
  for (int k = 0; k < 50; ++k) {
    moving.velocity[1] = d * rate * Vec3(-std::sin(angle), std::cos(angle), 0);
    angle += rate * s.time_step();
    moving.position[1] = d * Vec3(std::cos(angle), std::sin(angle), 0);
    s.step();
  }
  const Vec3 n_later = (q.position[1] - q.position[0]).normalized();
  const double f_n_later = -q.force[0].dot(n_later);
  EXPECT_NEAR(f_n_later, kKn * squeeze, 1e-6 * kKn * squeeze);
  EXPECT_NEAR((q.force[0] + f_n_later * n_later).norm(), 0.5 * f_n_later, 1e-9 * f_n_later);
  // Energy: what the contact keeps is not booked as released.
  const double released = s.energy().broken;
  const double bond_energy = 0.5 * kRt * kRt / kKt + 0.5 * kKn * squeeze * squeeze;
  const double kept =
      0.5 * kKn * squeeze * squeeze + 0.5 * (0.5 * kKn * squeeze) * (0.5 * kKn * squeeze) / kKt;
  EXPECT_NEAR(released, bond_energy - kept, 0.02 * (bond_energy - kept));
}

// The signed Mohr-Coulomb envelope (Yade's JCFpm): tension lowers the shear strength,
// R_T - mu_b F_n with F_n > 0 in tension.
TEST(TwoParticle, MohrCoulombBondShearStrengthFallsInTension) {
  const double mu_b = 0.5, stretch = 3e-5;  // F_n = 30 N of tension, R_n = 50 N
  Simulation s = mohr_coulomb_pair(mu_b);
  s.particles().position[1].x() += stretch;
  const auto [tangential, normal] = orbit_until_break(s);
  ASSERT_EQ(s.breaks().size(), 1u);
  EXPECT_EQ(s.breaks()[0].type, BondFailure::kShear);
  EXPECT_NEAR(normal, -kKn * stretch, 1e-6 * kKn * stretch);
  const double expected = kRt - mu_b * kKn * stretch;  // 25 N
  EXPECT_LE(tangential, expected);
  EXPECT_NEAR(tangential, expected, 0.005 * expected);
}

namespace {

// Moves particle 1 to x on the axis, steps once and returns the normal force on 0, positive
// when the pair pushes apart [N].
double push_at(Simulation& s, double x) {
  s.particles().position[1] = Vec3(x, 0, 0);
  s.invalidate();
  s.step();
  return -s.particles().force[0].x();
}

// Two held spheres on the x axis with their surfaces `gap` apart, bonded there.
Simulation pair_bonded_across(double gap) {
  Particles p;
  p.add(Vec3::Zero(), kRadius, kDensity);
  p.add(Vec3(2 * kRadius + gap, 0, 0), kRadius, kDensity);
  p.fixed = {1, 1};
  Simulation s(std::move(p), options());
  s.add_bond(0, 1);
  return s;
}

}  // namespace

// A pair installed across a gap and left unbonded (a slit pair, or a bond broken at rest)
// bears compression from its installed length, until it separates. Then it is an ordinary pair
// of spheres: it pushes only once the surfaces touch again, as Yade's JCFpm, which deletes the
// interaction and makes contacts anew on touch.
TEST(TwoParticle, SeparatedUnbondedPairTouchesAgainOnlyAtTheSurfaces) {
  const double gap = 0.4 * kRadius, rest = 2 * kRadius + gap;
  Simulation s = pair_bonded_across(gap);
  ASSERT_EQ(s.release_bonds([](int, int) { return true; }), 1);
  const double squeeze = 1e-5;
  EXPECT_NEAR(push_at(s, rest - squeeze), kKn * squeeze, 1e-6 * kKn * squeeze);  // installed
  EXPECT_EQ(push_at(s, rest + 0.5 * gap), 0.0);  // apart from its rest length and the surfaces
  EXPECT_EQ(push_at(s, rest - squeeze), 0.0);    // back within the rest length: no touch
  EXPECT_EQ(s.touching_contacts(), 0);
  const double overlap = 1e-5;
  EXPECT_NEAR(push_at(s, 2 * kRadius - overlap), kKn * overlap, 1e-6 * kKn * overlap);
  // Across a rebuild and far apart, the same: it does not come back to its installed reach.
  EXPECT_EQ(push_at(s, 3 * rest), 0.0);
  EXPECT_EQ(push_at(s, rest - squeeze), 0.0);
}

// A bond across a gap broken in tension falls apart and, like the slit pair, touches again
// only at the surfaces.
TEST(TwoParticle, BondBrokenInTensionAcrossAGapTouchesAgainOnlyAtTheSurfaces) {
  const double gap = 0.4 * kRadius, rest = 2 * kRadius + gap;
  Simulation s = pair_bonded_across(gap);
  const double beyond = 1.5 * kRn / kKn;
  push_at(s, rest + beyond);
  ASSERT_EQ(s.breaks().size(), 1u);
  EXPECT_EQ(s.breaks()[0].type, BondFailure::kTensile);
  EXPECT_EQ(push_at(s, rest + beyond), 0.0);
  EXPECT_EQ(push_at(s, rest - 1e-5), 0.0);
  EXPECT_NEAR(push_at(s, 2 * kRadius - 1e-5), kKn * 1e-5, 1e-6 * kKn * 1e-5);
}

// A pair bonded while overlapping (rest length below r_i + r_j), broken in tension: once apart
// from the touch of its surfaces it pushes from r_i + r_j again, with no jump (no force at the
// moment the reach changes).
TEST(TwoParticle, OverlappingBondBrokenInTensionTouchesAtTheSurfaces) {
  const double overlap = 1e-4, rest = 2 * kRadius - overlap;
  Simulation s = held_pair(true, overlap);
  push_at(s, rest + 1.5 * kRn / kKn);  // broken, still within the radius sum
  ASSERT_EQ(s.breaks().size(), 1u);
  EXPECT_EQ(push_at(s, rest + 1e-5), 0.0);
  EXPECT_NEAR(push_at(s, rest - 5e-6), kKn * 5e-6, 1e-6 * kKn * 5e-6);  // from its rest length
  EXPECT_EQ(push_at(s, 2 * kRadius + 1e-6), 0.0);                       // apart from the surfaces
  EXPECT_NEAR(push_at(s, 2 * kRadius - 1e-6), kKn * 1e-6, 1e-6 * kKn * 1e-6);
}
