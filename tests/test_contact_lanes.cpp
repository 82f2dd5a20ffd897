// The lane contact law must give the scalar function's bits in each lane: the kernel evaluates
// contacts eight (or four, or two) at a time and its results may not depend on the grouping.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "kernel/contact_lanes_avx.hpp"
#include "kernel/law_contact_pair_lanes.hpp"

using namespace rockdem::kernel;

namespace {

struct ScalarContact {
  ContactPairBodies bodies;
  double reach;
  Vec3 shear, moment;
};

struct Outputs {
  Vec3 force, torque_i, torque_j, shear, moment;
  double work;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

// A pair about as often apart as touching, its shear history small (sticking) or large
// (sliding), none, or along the normal (the projection vanishes), and the same for the rolling
// moment: every branch of the scalar law that the lanes write as a select.
ScalarContact random_contact(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 1.5), unit(0.0, 1.0);
  const auto vec = [&](double s) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * s; };
  ScalarContact c;
  auto& b = c.bodies;
  b.radius_i = 1e-3 * pos(rng);
  b.radius_j = 1e-3 * pos(rng);
  b.position_i = vec(0.05);
  const Vec3 axis = vec(1.0).normalized();
  c.reach = (b.radius_i + b.radius_j) * (1.0 + 0.01 * u(rng));
  b.position_j = b.position_i + axis * c.reach * (1.0 + 3e-3 * u(rng));
  b.velocity_i = vec(0.5);
  b.velocity_j = vec(0.5);
  b.spin_i = vec(300.0);
  b.spin_j = vec(300.0);
  b.mass_i = 1e-5 * pos(rng);
  b.mass_j = 1e-5 * pos(rng);
  const double shear = 2e-5 * unit(rng), moment = 6e-3 * unit(rng);
  c.shear = kind == 0 ? Vec3(Vec3::Zero()) : kind == 1 ? Vec3(axis * 1e-6) : vec(shear);
  c.moment = kind == 2 ? Vec3(Vec3::Zero()) : kind == 1 ? Vec3(axis * 1e-3) : vec(moment);
  return c;
}

Outputs scalar_outputs(const FrictionalParams& law, const RollingParams& rolling,
                       const ScalarContact& c, double dt) {
  Outputs o;
  o.shear = c.shear;
  o.moment = c.moment;
  const auto r = contact_pair_force(law, rolling, c.bodies, c.reach, o.shear, o.moment, dt);
  o.force = r.force_on_i, o.torque_i = r.torque_i, o.torque_j = r.torque_j, o.work = r.work;
  return o;
}

void expect_same(const Outputs& lane, const Outputs& scalar, const std::string& where) {
  ASSERT_TRUE(same_bits(lane.force, scalar.force)) << where << ": force";
  ASSERT_TRUE(same_bits(lane.torque_i, scalar.torque_i)) << where << ": torque i";
  ASSERT_TRUE(same_bits(lane.torque_j, scalar.torque_j)) << where << ": torque j";
  ASSERT_TRUE(same_bits(lane.shear, scalar.shear)) << where << ": shear";
  ASSERT_TRUE(same_bits(lane.moment, scalar.moment)) << where << ": moment";
  ASSERT_TRUE(same_bits(lane.work, scalar.work)) << where << ": work";
}

template <class D>
void expect_lanes_match(const FrictionalParams& law, const RollingParams& rolling,
                        const ScalarContact* c, double dt) {
  constexpr int L = D::kLanes;
  using V = LaneVec3<D>;
  const Vec3 *xi[L], *xj[L], *vi[L], *vj[L], *wi[L], *wj[L], *shear_in[L], *moment_in[L];
  double ri[L], rj[L], mi[L], mj[L], reach[L], work[L];
  for (int l = 0; l < L; ++l) {
    const auto& b = c[l].bodies;
    xi[l] = &b.position_i, xj[l] = &b.position_j, vi[l] = &b.velocity_i, vj[l] = &b.velocity_j;
    wi[l] = &b.spin_i, wj[l] = &b.spin_j, shear_in[l] = &c[l].shear, moment_in[l] = &c[l].moment;
    ri[l] = b.radius_i, rj[l] = b.radius_j, mi[l] = b.mass_i, mj[l] = b.mass_j;
    reach[l] = c[l].reach;
  }
  const ContactLanesInput<D> in{V::gather(xi), V::gather(xj), V::gather(vi),   V::gather(vj),
                                V::gather(wi), V::gather(wj), D::gather(ri),   D::gather(rj),
                                D::gather(mi), D::gather(mj), D::gather(reach)};
  V shear = V::gather(shear_in), moment = V::gather(moment_in);
  const auto r = contact_pair_force_lanes(law, rolling, in, shear, moment, dt);
  Outputs out[L];
  Vec3 *force[L], *torque_i[L], *torque_j[L], *shear_out[L], *moment_out[L];
  for (int l = 0; l < L; ++l)
    force[l] = &out[l].force, torque_i[l] = &out[l].torque_i, torque_j[l] = &out[l].torque_j,
    shear_out[l] = &out[l].shear, moment_out[l] = &out[l].moment;
  r.force_on_i.scatter(force);
  r.torque_i.scatter(torque_i);
  r.torque_j.scatter(torque_j);
  shear.scatter(shear_out);
  moment.scatter(moment_out);
  r.work.scatter(work);
  for (int l = 0; l < L; ++l) {
    out[l].work = work[l];
    expect_same(out[l], scalar_outputs(law, rolling, c[l], dt),
                std::to_string(L) + " lanes, lane " + std::to_string(l));
  }
}

// The kernel's AVX entry point, on particle and contact arrays read through index lists in
// another order than the lanes'.
void expect_avx_group_matches(const FrictionalParams& law, const RollingParams& rolling,
                              const ScalarContact* c, double dt) {
  constexpr int L = kAvxContactLanes;
  std::vector<Vec3> x(2 * L), v(2 * L), w(2 * L);
  std::vector<Vec3> shear(L), moment(L), force(L), torque_i(L), torque_j(L);
  std::vector<double> radius(2 * L), mass(2 * L), reach(L), work(L, -1.0);
  std::vector<int> i(L), j(L);
  std::vector<long> contacts(L);
  for (int l = 0; l < L; ++l) {
    const auto& b = c[l].bodies;
    const int a = l % 2 ? 2 * l + 1 : 2 * l, d = l % 2 ? 2 * l : 2 * l + 1;
    x[a] = b.position_i, x[d] = b.position_j, v[a] = b.velocity_i, v[d] = b.velocity_j;
    w[a] = b.spin_i, w[d] = b.spin_j, radius[a] = b.radius_i, radius[d] = b.radius_j;
    mass[a] = b.mass_i, mass[d] = b.mass_j;
    const long k = L - 1 - l;
    contacts[l] = k;
    i[k] = a, j[k] = d;
    shear[k] = c[l].shear, moment[k] = c[l].moment, reach[k] = c[l].reach;
  }
  const ContactArraysView view{x.data()->data(),
                               v.data()->data(),
                               w.data()->data(),
                               radius.data(),
                               mass.data(),
                               i.data(),
                               j.data(),
                               reach.data(),
                               shear.data()->data(),
                               moment.data()->data(),
                               force.data()->data(),
                               torque_i.data()->data(),
                               torque_j.data()->data(),
                               work.data()};
  compute_contact_group_avx(law, rolling, view, contacts.data(), dt);
  for (int l = 0; l < L; ++l) {
    const long k = contacts[l];
    const Outputs out{force[k], torque_i[k], torque_j[k], shear[k], moment[k], work[k]};
    expect_same(out, scalar_outputs(law, rolling, c[l], dt), "AVX lane " + std::to_string(l));
  }
}

// Which branches a contact takes in the scalar law: apart, sticking, sliding, and (with
// rolling resistance) rolling plastically.
struct Branches {
  int apart = 0, sticking = 0, sliding = 0, rolling_slip = 0;
  void count(const FrictionalParams& law, const RollingParams& rolling, const ScalarContact& c) {
    Vec3 shear = c.shear, moment = c.moment;
    const auto k = sphere_pair_kinematics(c.bodies.position_i, c.bodies.position_j,
                                          c.bodies.radius_i, c.bodies.radius_j, c.bodies.velocity_i,
                                          c.bodies.velocity_j, c.bodies.spin_i, c.bodies.spin_j);
    const auto r = frictional_force(law, k, c.reach - k.distance, shear, 1.0, 1e-7);
    if (!r.touching) {
      ++apart;
      return;
    }
    ++(r.slip_work > 0.0 ? sliding : sticking);
    rolling_slip +=
        rolling_resistance(rolling, k.normal, c.bodies.spin_i, c.bodies.spin_j, c.bodies.radius_i,
                           c.bodies.radius_j, r.normal_force, moment, 1e-7) > 0.0;
  }
};

const FrictionalParams kPlain{1e6, 4e5, 0.5, 0.0};
const FrictionalParams kViscous{1e6, 4e5, 0.5, 0.3};
const RollingParams kRolling{4e5, 1.0};
const RollingParams kNoRolling{4e5, 0.0};

}  // namespace

TEST(ContactLaw, LanesMatchScalarBitForBit) {
  std::mt19937_64 rng(20261221);
  Branches seen;
  for (int trial = 0; trial < 20000; ++trial) {
    ScalarContact c[4];
    for (int l = 0; l < 4; ++l) c[l] = random_contact(rng, (trial + l) % 3);
    const FrictionalParams& law = trial % 2 ? kPlain : kViscous;
    const RollingParams& rolling = trial % 3 ? kRolling : kNoRolling;
    expect_lanes_match<Double2>(law, rolling, c, 1e-7);
    expect_lanes_match<Double4>(law, rolling, c, 1e-7);
    if (HasFatalFailure()) return;
    seen.count(kPlain, kRolling, c[0]);
  }
  EXPECT_GT(seen.apart, 1000);
  EXPECT_GT(seen.sticking, 1000);
  EXPECT_GT(seen.sliding, 1000);
  EXPECT_GT(seen.rolling_slip, 1000);
}

TEST(ContactLaw, AvxGroupMatchesScalarBitForBit) {
  if (!avx_contact_lanes_available()) GTEST_SKIP() << "no AVX on this CPU or in this build";
  std::mt19937_64 rng(20261222);
  Branches seen;
  for (int trial = 0; trial < 10000; ++trial) {
    ScalarContact c[kAvxContactLanes];
    for (int l = 0; l < kAvxContactLanes; ++l) c[l] = random_contact(rng, (trial + l) % 3);
    expect_avx_group_matches(trial % 2 ? kPlain : kViscous, trial % 3 ? kRolling : kNoRolling, c,
                             1e-7);
    if (HasFatalFailure()) return;
    for (const auto& contact : c) seen.count(kPlain, kRolling, contact);
  }
  EXPECT_GT(seen.apart, 1000);
  EXPECT_GT(seen.sticking, 1000);
  EXPECT_GT(seen.sliding, 1000);
  EXPECT_GT(seen.rolling_slip, 1000);
}
