#pragma once
// One 3-vector per SIMD lane and the pair geometry on several pairs at once (D = Double2: two
// pairs, Double4: four, avx::DoubleAvx8: eight). sphere_pair_kinematics_lanes and
// update_shear_displacement_lanes repeat pair_kinematics.hpp operation for operation, in
// Eigen's evaluation order (squared norms and dot products summed x, y, z left to right), so
// each lane's result is bit for bit the scalar one's; the bond and contact lane laws build on
// them (tests/test_bond_lanes.cpp, tests/test_contact_lanes.cpp). Change both or neither.
#include "kernel/double2.hpp"
#include "kernel/pair_kinematics.hpp"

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

/// PairKinematics, one pair per lane.
template <class D>
struct PairKinematicsLanes {
  LaneVec3<D> normal, relative_velocity;
  D distance, arm_i, arm_j, twist_rate;
};

/// sphere_pair_kinematics, one pair per lane.
template <class D>
[[gnu::always_inline]] inline PairKinematicsLanes<D> sphere_pair_kinematics_lanes(
    const LaneVec3<D>& position_i, const LaneVec3<D>& position_j, D radius_i, D radius_j,
    const LaneVec3<D>& velocity_i, const LaneVec3<D>& velocity_j, const LaneVec3<D>& spin_i,
    const LaneVec3<D>& spin_j) {
  PairKinematicsLanes<D> k;
  const LaneVec3<D> d = position_j - position_i;
  k.distance = sqrt(dot(d, d));
  k.normal = {d.x / k.distance, d.y / k.distance, d.z / k.distance};
  k.arm_i = k.distance * radius_i / (radius_i + radius_j);
  k.arm_j = k.distance - k.arm_i;
  k.relative_velocity =
      velocity_j - velocity_i - cross(k.arm_i * spin_i + k.arm_j * spin_j, k.normal);
  k.twist_rate = D(0.5) * dot(spin_i + spin_j, k.normal);
  return k;
}

/// update_shear_displacement, one pair per lane: the rotation applies where |u_T| > 0, the
/// length restoring where the projection is non-zero too.
template <class D>
[[gnu::always_inline]] inline void update_shear_displacement_lanes(LaneVec3<D>& shear,
                                                                   const PairKinematicsLanes<D>& k,
                                                                   double dt) {
  using V = LaneVec3<D>;
  const D zero(0.0), step(dt);
  const D length = sqrt(dot(shear, shear));
  V turned = shear - dot(shear, k.normal) * k.normal;
  turned = turned + (k.twist_rate * step) * cross(k.normal, turned);
  const D projected = sqrt(dot(turned, turned));
  const auto rescale = projected > zero;
  turned = select(rescale, (length / select(rescale, projected, D(1.0))) * turned, turned);
  shear = select(length > zero, turned, shear);
  const V slip = k.relative_velocity - dot(k.relative_velocity, k.normal) * k.normal;
  shear = shear + step * slip;
}

}  // namespace rockdem::kernel
