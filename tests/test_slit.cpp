// Slit interfaces (kernel::Simulation::slit_bonds): a pair installed as an unbonded interface
// pushes back from its installed length, even across a gap, slides by Coulomb's law, never
// pulls, and keeps doing so after the neighbour list is rebuilt.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/pair_draw.hpp"
#include "kernel/simulation.hpp"

using namespace rockdem::kernel;

namespace {

constexpr double kRadius = 1e-3, kDensity = 2500.0, kGap = 0.5 * kRadius;
constexpr double kKn = 1e6, kKt = 4e5, kFriction = 0.5;

SimulationOptions options() {
  SimulationOptions o;
  o.bond = {kKn, kKt, 50.0, 40.0, 0.0};
  o.friction = kFriction;
  o.local_damping = 0.0;
  o.viscous_damping = 0.0;
  return o;
}

// Two held spheres on the x axis with a surface gap wider than the default skin (0.3 r),
// slit at installation.
Simulation slit_pair() {
  Particles p;
  p.add(Vec3::Zero(), kRadius, kDensity);
  p.add(Vec3(2 * kRadius + kGap, 0, 0), kRadius, kDensity);
  p.fixed = {1, 1};
  Simulation s(std::move(p), options());
  EXPECT_EQ(s.bond_neighbours(0.8), 1);
  EXPECT_EQ(s.slit_bonds(1.0, 3), 1);
  return s;
}

// Puts sphere 1 at `x` on the axis, rebuilds the lists (as any move of a held sphere must),
// and takes one step at rest.
double normal_force_at(Simulation& s, double x) {
  s.particles().position[1] = Vec3(x, 0, 0);
  s.particles().velocity[1].setZero();
  s.invalidate();
  s.step();
  return s.particles().force[0].x();  // negative: sphere 0 is pushed away from 1
}

Simulation lattice(int n) {
  Particles p;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z) p.add(2 * kRadius * Vec3(x, y, z), kRadius, kDensity);
  Simulation s(std::move(p), options());
  s.bond_neighbours(0.1);
  return s;
}

}  // namespace

// Once it opens past its installed length the slit has separated: like a broken bond, it
// touches again only where the surfaces do (Yade's JCFpm deletes such an interaction).
TEST(SlitInterface, PushesBackFromItsInstalledLengthAcrossAGapUntilItOpens) {
  Simulation s = slit_pair();
  EXPECT_EQ(s.intact_bond_count(), 0);
  EXPECT_TRUE(s.breaks().empty());
  const double rest = 2 * kRadius + kGap, squeeze = 1e-3 * kRadius;
  EXPECT_NEAR(normal_force_at(s, rest - squeeze), -kKn * squeeze, 1e-9 * kKn * squeeze);
  EXPECT_NEAR(normal_force_at(s, rest - 2 * squeeze), -2 * kKn * squeeze, 1e-9 * kKn * squeeze);
  EXPECT_EQ(normal_force_at(s, rest + squeeze), 0.0);  // no tension; now separated
  EXPECT_EQ(normal_force_at(s, rest - 2 * squeeze), 0.0);
  EXPECT_EQ(normal_force_at(s, rest + kRadius), 0.0);
  EXPECT_NEAR(normal_force_at(s, 2 * kRadius - squeeze), -kKn * squeeze, 1e-9 * kKn * squeeze);
  EXPECT_TRUE(s.breaks().empty());
}

TEST(SlitInterface, SlidesAtTheCoulombLimitUnderCompression) {
  Simulation s = slit_pair();
  const double rest = 2 * kRadius + kGap, squeeze = 1e-3 * kRadius;
  const double pressed = -normal_force_at(s, rest - squeeze);
  // Drag sphere 1 sideways at constant centre distance: the shear spring loads at k_T
  // until it reaches friction x the normal force, then slips.
  auto& p = s.particles();
  const double v = 0.01;
  double largest = 0.0;
  for (int k = 0; k < 4000; ++k) {
    p.velocity[1] = Vec3(0, v, 0);
    s.step();
    p.position[1] += p.velocity[1] * s.time_step();
    largest = std::max(largest, std::abs(p.force[0].y()));
  }
  const double travel = 4000 * v * s.time_step();
  ASSERT_GT(kKt * travel, 2.0 * kFriction * pressed);  // it must have reached the limit
  EXPECT_NEAR(largest, kFriction * pressed, 0.01 * kFriction * pressed);
}

TEST(SlitInterface, SlitsADrawnFractionReproduciblyFromTheSeed) {
  Simulation a = lattice(10), b = lattice(10), c = lattice(10);
  const int bonds = a.bond_count();
  ASSERT_EQ(bonds, 3 * 10 * 10 * 9);
  const int slit = a.slit_bonds(0.3, 7);
  // Binomial: 4 standard deviations either side of 0.3 N.
  const double sd = std::sqrt(bonds * 0.3 * 0.7);
  EXPECT_NEAR(slit, 0.3 * bonds, 4.0 * sd);
  EXPECT_EQ(a.intact_bond_count(), bonds - slit);
  EXPECT_DOUBLE_EQ(a.coordination_number(), 2.0 * (bonds - slit) / 1000.0);
  EXPECT_EQ(b.slit_bonds(0.3, 7), slit);
  EXPECT_EQ(a.bond_intact(), b.bond_intact());
  c.slit_bonds(0.3, 8);
  EXPECT_NE(a.bond_intact(), c.bond_intact());
}

TEST(SlitInterface, FractionEndsAndBadFractions) {
  Simulation a = lattice(4);
  EXPECT_EQ(a.slit_bonds(0.0, 1), 0);
  EXPECT_EQ(a.slit_bonds(1.0, 1), a.bond_count());
  EXPECT_EQ(a.intact_bond_count(), 0);
  EXPECT_THROW(a.slit_bonds(-0.1, 1), std::invalid_argument);
  EXPECT_THROW(a.slit_bonds(std::nan(""), 1), std::invalid_argument);
}

// The draw of seed s on pair (i, j) must not be the draw of a nearby seed on a relabelled pair:
// the old seeding (raw seed XOR-ed into the pair key) failed this with correlation 1.
TEST(PairDraw, NearbySeedsDrawIndependentlyOnRelabelledPairs) {
  constexpr int kSide = 100;  // 10,000 pairs: the sample correlation's standard error is 0.01
  for (std::uint64_t d = 1; d < 16; ++d) {
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (int i = 0; i < kSide; ++i)
      for (int j = 0; j < kSide; ++j) {
        const double x = pair_uniform(7, i, j);
        const double y = pair_uniform(7 ^ d, i, j ^ static_cast<int>(d));
        sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
      }
    const double n = kSide * kSide;
    const double cov = sxy / n - sx * sy / (n * n);
    const double corr =
        cov / std::sqrt((sxx / n - sx * sx / (n * n)) * (syy / n - sy * sy / (n * n)));
    EXPECT_LT(std::abs(corr), 0.05) << "seed offset " << d;
    // Uniform on [0, 1): mean 1/2 with standard error sqrt(1/12 / n) = 0.0029 (x is seed 7's
    // draw every time; y is each nearby seed's).
    EXPECT_NEAR(sy / n, 0.5, 0.012) << "seed offset " << d;
  }
}
