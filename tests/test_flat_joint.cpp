// The flat-joint bond (kernel/law_flat_joint.hpp) against closed forms of one interface: the
// stiffnesses of a disc of N equal springs, element-by-element breaking under bending, the
// compression-only response of broken elements, the element time-step bound against the
// pair's assembled eigenvalues, and a slit interface that separates. The energy budget of a
// flat-jointed UCS is in test_energy.cpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "kernel/law_flat_joint.hpp"
#include "kernel/simulation.hpp"
#include "kernel/time_step.hpp"

using namespace rockdem;
using kernel::Vec3;

namespace {

constexpr double kR = 1e-3;
const kernel::BondBrittleParams kBond{1e6, 4e5, 50.0, 200.0, 0.0, 0.0};

// Sphere i at the origin, j on +z at the rest length 2R; n = +z.
struct Pair {
  Vec3 xj = Vec3(0, 0, 2 * kR), vi = Vec3::Zero(), vj = Vec3::Zero();
  Vec3 wi = Vec3::Zero(), wj = Vec3::Zero();
  kernel::PairKinematics kinematics() const {
    return kernel::sphere_pair_kinematics(Vec3::Zero(), xj, kR, kR, vi, vj, wi, wj);
  }
};

kernel::FlatJointState fresh_joint() {
  kernel::FlatJointState s;
  s.axis = Vec3::UnitX();
  return s;
}

// Turns j by angle/2 about `axis` and i by -angle/2 in one step of 1 s (a relative rotation
// with no motion of the contact point) and returns the interface's response.
kernel::FlatJointResult rotate_j(kernel::FlatJointState& s, int elements, double rho,
                                 const Vec3& axis, double angle, double u_n = 0.0) {
  Pair p;
  p.xj.z() += u_n;
  p.wj = 0.5 * angle * axis;
  p.wi = -0.5 * angle * axis;
  return kernel::flat_joint_force(kBond, 0.5, elements, rho, p.kinematics(), p.wi, p.wj, 2 * kR, s,
                                  1.0, 1.0);
}

}  // namespace

TEST(FlatJoint, SectorCentroidIsTwoThirdsOfTheRadiusTimesTheChordFactor) {
  // A half disc (N = 2) has its centroid at 4R/(3 pi); a thin sector tends to 2R/3.
  EXPECT_NEAR(kernel::flat_joint_centroid(1.0, 2), 4.0 / (3.0 * M_PI), 1e-15);
  EXPECT_NEAR(kernel::flat_joint_centroid(1.0, 1000), 2.0 / 3.0, 2e-6);
}

TEST(FlatJoint, IntactInterfaceHasTheBondsAxialStiffnessAndNoMoment) {
  auto s = fresh_joint();
  const auto r = rotate_j(s, 4, 0.6 * kR, Vec3::UnitX(), 0.0, 1e-5);
  EXPECT_NEAR(r.force_on_i.z(), kBond.k_n * 1e-5, 1e-12);
  EXPECT_NEAR(r.moment_on_i.norm(), 0.0, 1e-15);
}

// N equal springs k_n/N on a ring of radius rho: bending stiffness k_n rho^2 / 2 about any
// in-plane axis (N >= 3), twisting stiffness k_T rho^2.
TEST(FlatJoint, BendingAndTwistingStiffnessAreThoseOfTheRingOfSprings) {
  const double rho = 0.6 * kR, angle = 1e-6;
  for (int elements : {3, 4, 8})
    for (const Vec3& axis : {Vec3(Vec3::UnitX()), Vec3(Vec3(1, 2, 0).normalized())}) {
      auto s = fresh_joint();
      const auto bend = rotate_j(s, elements, rho, axis, angle);
      // The moment on i turns it after j: along +axis.
      EXPECT_NEAR(bend.moment_on_i.dot(axis), 0.5 * kBond.k_n * rho * rho * angle, 1e-9 * 1e-9)
          << elements;
      EXPECT_NEAR((bend.moment_on_i - bend.moment_on_i.dot(axis) * axis).norm(), 0.0, 1e-20);
      EXPECT_NEAR(bend.force_on_i.norm(), 0.0, 1e-15);
    }
  auto s = fresh_joint();
  const auto twist = rotate_j(s, 4, rho, Vec3::UnitZ(), angle);
  EXPECT_NEAR(twist.moment_on_i.z(), kBond.k_T * rho * rho * angle,
              1e-9 * kBond.k_T * rho * rho * angle);
}

// Bending opens the elements on one side: the one farthest out breaks first, at
// k_n/N rho sin(pi/N... its lever) theta = R_n/N, and the interface stays bonded through the rest.
TEST(FlatJoint, BendingBreaksTheOuterElementFirstAndTheInterfaceHolds) {
  const int elements = 4;
  const double rho = 0.6 * kR;
  // Elements at 45, 135, 225, 315 degrees; rotating j about +y opens those at x < 0 by
  // theta rho / sqrt(2). The first two break together when (k_n/4) theta rho/sqrt2 = R_n/4.
  const double theta_break = kBond.R_n / kBond.k_n * std::sqrt(2.0) / rho;
  auto s = fresh_joint();
  auto r = rotate_j(s, elements, rho, Vec3::UnitY(), 0.99 * theta_break);
  EXPECT_EQ(r.broken_now, 0);
  EXPECT_EQ(s.bonded(elements), 4);
  r = rotate_j(s, elements, rho, Vec3::UnitY(), 0.02 * theta_break);
  EXPECT_EQ(r.broken_now, 2);
  EXPECT_EQ(r.last_failure, kernel::BondFailure::kTensile);
  EXPECT_EQ(s.bonded(elements), 2);
  EXPECT_GT(r.released, 0.0);
  // The two broken elements now bear no tension: the moment is the remaining pair's only,
  // k_n/4 (theta rho/sqrt2) (rho/sqrt2) x 2, half the intact value.
  const double theta = 1.01 * theta_break;
  EXPECT_NEAR(r.moment_on_i.y(), 0.25 * kBond.k_n * rho * rho * theta, 1e-6 * r.moment_on_i.y());
}

// A broken interface under compression resists rolling through its normal forces alone: as
// the pair rolls, the elements on the opening side lift off and the moment is the compressed
// side's, and it bears no tension at all.
TEST(FlatJoint, BrokenInterfaceResistsRollingOnlyThroughCompression) {
  const int elements = 4;
  const double rho = 0.6 * kR, squeeze = 1e-6;
  auto s = fresh_joint();
  s.broken.fill(1);
  const double lever = rho / std::sqrt(2.0);
  // Compressed by `squeeze`, rolled well past lift-off (theta lever = 3 squeeze).
  const double theta = 3.0 * squeeze / lever;
  const auto r = rotate_j(s, elements, rho, Vec3::UnitY(), theta, -squeeze);
  const double k_e = kBond.k_n / elements;
  const double closing = squeeze + theta * lever;  // the two elements at x > 0
  EXPECT_NEAR(r.force_on_i.z(), -2.0 * k_e * closing, 1e-9);
  EXPECT_NEAR(r.moment_on_i.y(), 2.0 * k_e * closing * lever, 1e-12);
  auto open = fresh_joint();
  open.broken.fill(1);
  const auto pulled = rotate_j(open, elements, rho, Vec3::UnitY(), 0.0, 1e-6);
  EXPECT_EQ(pulled.force_on_i.norm(), 0.0);
}

// The element bound with the interface's rotational springs (the larger of bending and
// twisting as k_roll) is at or above the top eigenvalue of the pair's assembled stiffness,
// found by differentiating the law itself: for equal and unequal spheres, k_T/k_n 0.1 to 1.
TEST(FlatJoint, ElementTimeStepBoundHoldsForTheAssembledPair) {
  for (double ratio : {0.1, 0.4, 1.0})
    for (double rj : {kR, 0.5 * kR}) {
      const kernel::BondBrittleParams bond{1e6, ratio * 1e6, 1e9, 1e9, 0.0, 0.0};
      const double ri = kR, density = 2500.0, rest = ri + rj;
      const double rho = kernel::flat_joint_centroid(std::min(ri, rj), 4);
      const double mi = 4.0 / 3.0 * M_PI * ri * ri * ri * density;
      const double mj = 4.0 / 3.0 * M_PI * rj * rj * rj * density;
      const double Ji = 0.4 * mi * ri * ri, Jj = 0.4 * mj * rj * rj;
      // K column by column: a small displacement (or rotation) of one degree of freedom in one
      // step of 1 s from the unloaded state; the law's forces are -K q.
      const double h = 1e-9;
      Eigen::Matrix<double, 12, 12> K;
      for (int q = 0; q < 12; ++q) {
        Vec3 xi = Vec3::Zero(), xj(0, 0, rest), vi = Vec3::Zero(), vj = Vec3::Zero();
        Vec3 wi = Vec3::Zero(), wj = Vec3::Zero();
        Vec3* dof[4] = {&vi, &wi, &vj, &wj};
        (*dof[q / 3])[q % 3] = h;
        xi += vi, xj += vj;
        const auto k = kernel::sphere_pair_kinematics(xi, xj, ri, rj, vi, vj, wi, wj);
        auto s = fresh_joint();
        const auto r = kernel::flat_joint_force(bond, 0.5, 4, rho, k, wi, wj, rest, s, 1.0, 1.0);
        const Vec3 lever = k.normal.cross(r.force_on_i);
        const Vec3 ti = k.arm_i * lever + r.moment_on_i, tj = k.arm_j * lever - r.moment_on_i;
        Eigen::Matrix<double, 12, 1> f;
        f << r.force_on_i, ti, -r.force_on_i, tj;
        K.col(q) = -f / h;
      }
      Eigen::Matrix<double, 12, 1> inv_sqrt_m;
      inv_sqrt_m << Vec3::Constant(1 / std::sqrt(mi)), Vec3::Constant(1 / std::sqrt(Ji)),
          Vec3::Constant(1 / std::sqrt(mj)), Vec3::Constant(1 / std::sqrt(Jj));
      const Eigen::Matrix<double, 12, 12> A = inv_sqrt_m.asDiagonal() * K * inv_sqrt_m.asDiagonal();
      const Eigen::Matrix<double, 12, 12> sym = 0.5 * (A + A.transpose());
      const double omega =
          std::sqrt(Eigen::SelfAdjointEigenSolver<decltype(sym)>(sym).eigenvalues().maxCoeff());
      const double k_roll = std::max(0.5 * bond.k_n, bond.k_T) * rho * rho;
      const double bound =
          kernel::interaction_frequency(bond.k_n, bond.k_T, mi, Ji, ri, mj, Jj, rj, k_roll);
      EXPECT_GE(bound, omega * (1 - 1e-6)) << "k_T/k_n " << ratio << " r_j " << rj;
      EXPECT_LT(bound, 1.5 * omega) << "the bound should stay close";
    }
}

// A slit interface (every element unbonded) bears compression, and once pulled open past the
// touch of the surfaces it is gone: the pair goes on as a contact that forms on touch.
TEST(FlatJoint, SlitInterfaceThatSeparatesBecomesAContactOnTouch) {
  kernel::Particles p;
  p.add(Vec3::Zero(), kR, 2500.0);
  p.add(Vec3(0, 0, 2 * kR), kR, 2500.0);
  kernel::SimulationOptions o;
  o.bond = kBond;
  o.flat_joint.elements = 4;
  o.local_damping = 0.0;
  kernel::Simulation s(std::move(p), o);
  s.add_bond(0, 1);
  EXPECT_EQ(s.slit_bonds(1.0, 1), 1);
  s.particles().position[1].z() -= 1e-6;  // pressed: a slit interface pushes back
  s.step();
  EXPECT_EQ(s.intact_bond_count(), 1);
  EXPECT_GT(s.particles().force[1].z(), 0.0);
  s.particles().position[1].z() += 2e-6;  // apart: no force, and the interface is gone
  s.particles().velocity[1] = Vec3::Zero();
  s.step();
  EXPECT_EQ(s.intact_bond_count(), 0);
  EXPECT_EQ(s.particles().force[1].norm(), 0.0);
  EXPECT_EQ(s.coordination_number(), 0.0);
}
