// The lane bond laws must give the scalar law's bits in each lane: the kernel evaluates
// bonds four (or two) at a time and its results may not depend on how bonds are grouped.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "kernel/bond_lanes_avx.hpp"
#include "kernel/law_bond_brittle_lanes.hpp"

using namespace rockdem::kernel;

namespace {

struct ScalarBond {
  Vec3 xi, xj, vi, vj, wi, wj, shear;
  double ri, rj, rest, mass;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

// A stretched, compressed or sheared bond near its rest state, with spin; some bonds carry no
// shear yet (the rotation branch is skipped) and some a shear exactly along the normal (the
// projection vanishes), the two branches the lanes must reproduce with selects.
ScalarBond random_bond(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 1.5);
  const auto vec = [&](double s) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * s; };
  ScalarBond b;
  b.ri = 1e-3 * pos(rng);
  b.rj = 1e-3 * pos(rng);
  b.xi = vec(0.05);
  const Vec3 axis = vec(1.0).normalized();
  b.rest = (b.ri + b.rj) * (1.0 + 0.01 * u(rng));
  b.xj = b.xi + axis * b.rest * (1.0 + 2e-3 * u(rng));
  b.vi = vec(0.5);
  b.vj = vec(0.5);
  b.wi = vec(300.0);
  b.wj = vec(300.0);
  b.mass = 1e-5 * pos(rng);
  b.shear = kind == 0 ? Vec3(Vec3::Zero()) : kind == 1 ? Vec3(axis * 1e-6) : vec(2e-5);
  return b;
}

// Runs the lane law on D::kLanes bonds and the scalar law on each, and compares every output
// bit for bit.
template <class D>
void expect_lanes_match(const BondBrittleParams& p, const ScalarBond* b, double dt) {
  constexpr int L = D::kLanes;
  using V = LaneVec3<D>;
  const Vec3 *xi[L], *xj[L], *vi[L], *vj[L], *wi[L], *wj[L], *shear_in[L];
  double ri[L], rj[L], rest[L], mass[L];
  for (int l = 0; l < L; ++l) {
    xi[l] = &b[l].xi, xj[l] = &b[l].xj, vi[l] = &b[l].vi, vj[l] = &b[l].vj;
    wi[l] = &b[l].wi, wj[l] = &b[l].wj, shear_in[l] = &b[l].shear;
    ri[l] = b[l].ri, rj[l] = b[l].rj, rest[l] = b[l].rest, mass[l] = b[l].mass;
  }
  const BondLanesInput<D> in{V::gather(xi),   V::gather(xj),  V::gather(vi), V::gather(vj),
                             V::gather(wi),   V::gather(wj),  D::gather(ri), D::gather(rj),
                             D::gather(rest), D::gather(mass)};
  V shear = V::gather(shear_in);
  const auto lanes = bond_brittle_force_lanes(p, in, shear, dt);
  Vec3 out[4][4];  // force, torque i, torque j, shear of each lane
  Vec3 *force[L], *torque_i[L], *torque_j[L], *shear_out[L];
  for (int l = 0; l < L; ++l)
    force[l] = &out[0][l], torque_i[l] = &out[1][l], torque_j[l] = &out[2][l],
    shear_out[l] = &out[3][l];
  lanes.force_on_i.scatter(force);
  lanes.torque_i.scatter(torque_i);
  lanes.torque_j.scatter(torque_j);
  shear.scatter(shear_out);
  for (int l = 0; l < L; ++l) {
    const ScalarBond& s = b[l];
    Vec3 scalar_shear = s.shear;
    const auto k = sphere_pair_kinematics(s.xi, s.xj, s.ri, s.rj, s.vi, s.vj, s.wi, s.wj);
    const auto r = bond_brittle_force(p, k, s.rest, scalar_shear, s.mass, dt);
    const Vec3 lever = k.normal.cross(r.force_on_i);
    ASSERT_TRUE(same_bits(out[0][l], r.force_on_i)) << L << " lanes, lane " << l;
    ASSERT_TRUE(same_bits(out[1][l], Vec3(k.arm_i * lever))) << L << " lanes, lane " << l;
    ASSERT_TRUE(same_bits(out[2][l], Vec3(k.arm_j * lever))) << L << " lanes, lane " << l;
    ASSERT_TRUE(same_bits(out[3][l], scalar_shear)) << L << " lanes, lane " << l;
    ASSERT_EQ(lanes.failure[l], r.failure) << L << " lanes, lane " << l;
  }
}

// Runs the AVX bond group (the kernel's entry point, on particle and bond arrays) on
// kAvxBondLanes bonds and the scalar law on each, and compares every output bit for bit.
void expect_avx_group_matches(const BondBrittleParams& p, const ScalarBond* b, double dt) {
  constexpr int L = kAvxBondLanes;
  // Particles 2l and 2l + 1 are bond l's ends, in reverse order for odd l (the group reads
  // through the bond's indices, not in order).
  std::vector<Vec3> x(2 * L), v(2 * L), w(2 * L), shear(L), force(L), torque_i(L), torque_j(L);
  std::vector<double> radius(2 * L), rest(L), mass(L);
  std::vector<int> i(L), j(L);
  std::vector<unsigned char> failure(L, 9);
  std::vector<long> bonds(L);
  for (int l = 0; l < L; ++l) {
    const int a = l % 2 ? 2 * l + 1 : 2 * l, c = l % 2 ? 2 * l : 2 * l + 1;
    x[a] = b[l].xi, x[c] = b[l].xj, v[a] = b[l].vi, v[c] = b[l].vj, w[a] = b[l].wi, w[c] = b[l].wj;
    radius[a] = b[l].ri, radius[c] = b[l].rj;
    const long k = L - 1 - l;  // lane l is bond k: the group reads through the list given
    bonds[l] = k;
    i[k] = a, j[k] = c;
    shear[k] = b[l].shear, rest[k] = b[l].rest, mass[k] = b[l].mass;
  }
  const BondArraysView view{x.data()->data(),
                            v.data()->data(),
                            w.data()->data(),
                            radius.data(),
                            i.data(),
                            j.data(),
                            rest.data(),
                            mass.data(),
                            shear.data()->data(),
                            force.data()->data(),
                            torque_i.data()->data(),
                            torque_j.data()->data(),
                            failure.data()};
  compute_bond_group_avx(p, view, bonds.data(), dt);
  for (int l = 0; l < L; ++l) {
    const ScalarBond& s = b[l];
    const long k = bonds[l];
    Vec3 scalar_shear = s.shear;
    const auto kin = sphere_pair_kinematics(s.xi, s.xj, s.ri, s.rj, s.vi, s.vj, s.wi, s.wj);
    const auto r = bond_brittle_force(p, kin, s.rest, scalar_shear, s.mass, dt);
    const Vec3 lever = kin.normal.cross(r.force_on_i);
    ASSERT_TRUE(same_bits(force[k], r.force_on_i)) << "AVX lane " << l;
    ASSERT_TRUE(same_bits(torque_i[k], Vec3(kin.arm_i * lever))) << "AVX lane " << l;
    ASSERT_TRUE(same_bits(torque_j[k], Vec3(kin.arm_j * lever))) << "AVX lane " << l;
    ASSERT_TRUE(same_bits(shear[k], scalar_shear)) << "AVX lane " << l;
    ASSERT_EQ(failure[k], static_cast<unsigned char>(r.failure)) << "AVX lane " << l;
  }
}

}  // namespace

TEST(BondLaw, AvxLanesMatchScalarBitForBit) {
  if (!avx_bond_lanes_available()) GTEST_SKIP() << "no AVX on this CPU or in this build";
  std::mt19937_64 rng(20261218);
  const BondBrittleParams plain{1e6, 4e5, 1.0, 6.0, 0.0, 0.0};
  const BondBrittleParams viscous_friction{1e6, 4e5, 1.0, 6.0, 0.3, 0.5};
  int outcomes[3] = {0, 0, 0};
  for (int trial = 0; trial < 10000; ++trial) {
    ScalarBond b[kAvxBondLanes];
    for (int l = 0; l < kAvxBondLanes; ++l) b[l] = random_bond(rng, (trial + l) % 3);
    expect_avx_group_matches(trial % 2 ? plain : viscous_friction, b, 1e-7);
    if (HasFatalFailure()) return;
    for (const auto& bond : b) {
      Vec3 shear = bond.shear;
      const auto k = sphere_pair_kinematics(bond.xi, bond.xj, bond.ri, bond.rj, bond.vi, bond.vj,
                                            bond.wi, bond.wj);
      ++outcomes[static_cast<int>(
          bond_brittle_force(plain, k, bond.rest, shear, 1.0, 1e-7).failure)];
    }
  }
  EXPECT_GT(outcomes[0], 1000);  // intact
  EXPECT_GT(outcomes[1], 1000);  // tensile
  EXPECT_GT(outcomes[2], 1000);  // shear
}

TEST(BondLaw, LanesMatchScalarBitForBit) {
  std::mt19937_64 rng(20261215);
  // Strengths around the forces these bonds carry, so that all three outcomes occur.
  const BondBrittleParams plain{1e6, 4e5, 1.0, 6.0, 0.0, 0.0};
  const BondBrittleParams viscous_friction{1e6, 4e5, 1.0, 6.0, 0.3, 0.5};
  int outcomes[3] = {0, 0, 0};
  for (int trial = 0; trial < 20000; ++trial) {
    ScalarBond b[4];
    for (int l = 0; l < 4; ++l) b[l] = random_bond(rng, (trial + l) % 3);
    const BondBrittleParams& p = trial % 2 ? plain : viscous_friction;
    expect_lanes_match<Double2>(p, b, 1e-7);
    expect_lanes_match<Double4>(p, b, 1e-7);
    if (HasFatalFailure()) return;
    Vec3 shear = b[0].shear;
    const auto k = sphere_pair_kinematics(b[0].xi, b[0].xj, b[0].ri, b[0].rj, b[0].vi, b[0].vj,
                                          b[0].wi, b[0].wj);
    ++outcomes[static_cast<int>(bond_brittle_force(plain, k, b[0].rest, shear, 1.0, 1e-7).failure)];
  }
  EXPECT_GT(outcomes[0], 100);  // intact
  EXPECT_GT(outcomes[1], 100);  // tensile
  EXPECT_GT(outcomes[2], 100);  // shear
}
