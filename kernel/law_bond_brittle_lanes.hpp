#pragma once
// The brittle bond law (law_bond_brittle.hpp) on several bonds at once, one per SIMD lane
// (D = Double2: two bonds, Double4: four). It repeats sphere_pair_kinematics,
// update_shear_displacement and bond_brittle_force operation for operation, in Eigen's
// evaluation order (squared norms and dot products summed x, y, z left to right), so each
// lane's result is bit for bit the scalar law's: the test BondLaw.LanesMatchScalarBitForBit
// checks it on random bonds. Change both or neither.
#include "kernel/double2.hpp"
#include "kernel/law_bond_brittle.hpp"

namespace rockdem::kernel {

template <class D>
struct LaneVec3 {
  static constexpr int kLanes = D::kLanes;
  D x, y, z;

  /// Lane l = *v[l].
  static LaneVec3 gather(const Vec3* const* v) {
    double c[3][kLanes];
    for (int l = 0; l < kLanes; ++l)
      for (int d = 0; d < 3; ++d) c[d][l] = (*v[l])[d];
    return {D::gather(c[0]), D::gather(c[1]), D::gather(c[2])};
  }
  /// *out[l] = lane l.
  void scatter(Vec3* const* out) const {
    double c[3][kLanes];
    x.scatter(c[0]);
    y.scatter(c[1]);
    z.scatter(c[2]);
    for (int l = 0; l < kLanes; ++l) *out[l] = Vec3(c[0][l], c[1][l], c[2][l]);
  }
};

template <class D>
LaneVec3<D> operator+(const LaneVec3<D>& a, const LaneVec3<D>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class D>
LaneVec3<D> operator-(const LaneVec3<D>& a, const LaneVec3<D>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class D>
LaneVec3<D> operator*(D s, const LaneVec3<D>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class D>
D dot(const LaneVec3<D>& a, const LaneVec3<D>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class D>
LaneVec3<D> cross(const LaneVec3<D>& a, const LaneVec3<D>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class D, class M>
LaneVec3<D> select(M m, const LaneVec3<D>& a, const LaneVec3<D>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

/// The bonds' inputs, one bond per lane (the scalar law's arguments).
template <class D>
struct BondLanesInput {
  LaneVec3<D> position_i, position_j, velocity_i, velocity_j, spin_i, spin_j;
  D radius_i, radius_j, rest_length, reduced_mass;
};

/// What the simulation loop keeps of each bond: the force on i, both torques, the failure.
template <class D>
struct BondLanesResult {
  LaneVec3<D> force_on_i, torque_i, torque_j;
  BondFailure failure[D::kLanes];
};

/// bond_brittle_force for one bond per lane; `shear` (the bonds' u_T) is updated as the
/// scalar law updates it. The torques are arm × (normal × force), as
/// Simulation::compute_bond_forces forms them from the scalar result.
template <class D>
[[gnu::always_inline]] inline BondLanesResult<D> bond_brittle_force_lanes(
    const BondBrittleParams& p, const BondLanesInput<D>& in, LaneVec3<D>& shear, double dt) {
  using V = LaneVec3<D>;
  // sphere_pair_kinematics
  const V d = in.position_j - in.position_i;
  const D distance = sqrt(dot(d, d));
  const V normal = {d.x / distance, d.y / distance, d.z / distance};
  const D arm_i = distance * in.radius_i / (in.radius_i + in.radius_j);
  const D arm_j = distance - arm_i;
  const V relative_velocity =
      in.velocity_j - in.velocity_i - cross(arm_i * in.spin_i + arm_j * in.spin_j, normal);
  const D twist_rate = D(0.5) * dot(in.spin_i + in.spin_j, normal);
  // update_shear_displacement: the rotation applies where |u_T| > 0, the length restoring
  // where the projection is non-zero too.
  const D zero(0.0), step(dt);
  const D length = sqrt(dot(shear, shear));
  V turned = shear - dot(shear, normal) * normal;
  turned = turned + (twist_rate * step) * cross(normal, turned);
  const D projected = sqrt(dot(turned, turned));
  const auto rescale = projected > zero;
  turned = select(rescale, (length / select(rescale, projected, D(1.0))) * turned, turned);
  shear = select(length > zero, turned, shear);
  const V slip = relative_velocity - dot(relative_velocity, normal) * normal;
  shear = shear + step * slip;
  // bond_brittle_force
  const D normal_force = D(p.k_n) * (distance - in.rest_length);
  const V shear_force = D(p.k_T) * shear;
  const D shear_magnitude = sqrt(dot(shear_force, shear_force));
  D normal_total = normal_force;
  if (p.viscous_ratio > 0.0)
    normal_total = normal_total + D(2.0 * p.viscous_ratio) * sqrt(in.reduced_mass * D(p.k_n)) *
                                      dot(relative_velocity, normal);
  BondLanesResult<D> r;
  r.force_on_i = normal_total * normal + shear_force;
  const V lever = cross(normal, r.force_on_i);
  r.torque_i = arm_i * lever;
  r.torque_j = arm_j * lever;
  // Failure, lane by lane as in the scalar law (max(0, -F_n) written out as a select).
  const D compression = zero - normal_force;
  const D shear_strength =
      D(p.R_T) + D(p.shear_friction) * select(zero < compression, compression, zero);
  const int tensile = (normal_force > D(p.R_n)).bits();
  const int sheared = (shear_magnitude > shear_strength).bits();
  for (int lane = 0; lane < D::kLanes; ++lane) {
    const int bit = 1 << lane;
    r.failure[lane] = (tensile & bit)   ? BondFailure::kTensile
                      : (sheared & bit) ? BondFailure::kShear
                                        : BondFailure::kNone;
  }
  return r;
}

}  // namespace rockdem::kernel
