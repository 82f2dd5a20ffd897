#pragma once
// Geometry of one interaction (the "geometry functor" of Yade's pipeline): everything a pair
// law needs to know about the two bodies, computed by the loop that owns the particle arrays.
#include "kernel/vec.hpp"

namespace rockdem::kernel {

struct PairKinematics {
  Vec3 normal;             ///< unit vector from body i towards body j [-]
  double distance;         ///< centre distance (sphere-wall: centre to plane) [m]
  double arm_i;            ///< distance from centre of i to the contact point [m]
  double arm_j;            ///< distance from centre of j to the contact point (0 for a wall) [m]
  Vec3 relative_velocity;  ///< velocity of j's material point at contact minus i's [m/s]
  double twist_rate;       ///< mean spin of the pair about the normal [rad/s]
};

/// Sphere-sphere kinematics; the contact point divides the centre line in the ratio r_i : r_j.
inline PairKinematics sphere_pair_kinematics(const Vec3& xi, const Vec3& xj, double ri, double rj,
                                             const Vec3& vi, const Vec3& vj, const Vec3& wi,
                                             const Vec3& wj) {
  PairKinematics k;
  const Vec3 d = xj - xi;
  k.distance = d.norm();
  k.normal = d / k.distance;
  k.arm_i = k.distance * ri / (ri + rj);
  k.arm_j = k.distance - k.arm_i;
  k.relative_velocity = vj - vi - (k.arm_i * wi + k.arm_j * wj).cross(k.normal);
  k.twist_rate = 0.5 * (wi + wj).dot(k.normal);
  return k;
}

/// Rotates the stored tangential displacement into the current contact plane, keeping its
/// length (the normal has tilted since the last step), turns it with the pair's twist, and adds
/// the tangential part of this step's relative displacement (eq. 13 in incremental form).
inline void update_shear_displacement(Vec3& shear, const PairKinematics& k, double dt) {
  const double length = shear.norm();
  if (length > 0.0) {
    shear -= shear.dot(k.normal) * k.normal;
    shear += (k.twist_rate * dt) * k.normal.cross(shear);
    const double projected = shear.norm();
    if (projected > 0.0) shear *= length / projected;
  }
  const Vec3 dv = k.relative_velocity - k.relative_velocity.dot(k.normal) * k.normal;
  shear += dv * dt;
}

}  // namespace rockdem::kernel
