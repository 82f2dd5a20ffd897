#pragma once
// Rolling resistance of a cohesionless sphere-sphere contact (the elastic-plastic spring model,
// Iwashita & Oda 1998; "type C" in Ai et al. 2011): a rotational spring k_r = k_T R*^2 resists
// the relative rolling of the pair, its moment capped at mu_r R* F_n. It stands in for the
// interlocking of angular grains that spheres lack: broken, compressed contacts resist
// rotation, which is what lets a bonded-sphere rock be much stronger in compression than in
// tension. Opt-in (mu_r = 0 leaves the seed paper's model unchanged).
#include <cmath>

#include "kernel/vec.hpp"

namespace rockdem::kernel {

struct RollingParams {
  double k_T;          ///< tangential contact stiffness [N/m]; k_r = k_T R*^2 [N m/rad]
  double coefficient;  ///< rolling friction mu_r [-]: |M_r| <= mu_r R* F_n
};

/// Effective rolling radius R* = r_i r_j / (r_i + r_j) [m].
inline double rolling_radius(double ri, double rj) { return ri * rj / (ri + rj); }

/// Updates `moment` (the rolling moment on body i, on j it is -moment [N m]) for this step's
/// relative rolling (w_i - w_j, the part perpendicular to the normal [rad/s]) under the
/// compressive normal force F_n [N]; returns the energy dissipated by plastic rolling [J].
inline double rolling_resistance(const RollingParams& p, const Vec3& normal, const Vec3& wi,
                                 const Vec3& wj, double ri, double rj, double normal_force,
                                 Vec3& moment, double dt) {
  const double radius = rolling_radius(ri, rj);
  // Keep the stored moment in the current contact plane, with its length.
  const double length = moment.norm();
  if (length > 0.0) {
    moment -= moment.dot(normal) * normal;
    const double projected = moment.norm();
    if (projected > 0.0) moment *= length / projected;
  }
  const Vec3 relative = wi - wj;
  const Vec3 rolling = relative - relative.dot(normal) * normal;
  const double k_r = p.k_T * radius * radius;
  moment -= k_r * dt * rolling;
  const double limit = p.coefficient * radius * std::max(0.0, normal_force);
  const double trial = moment.norm();
  if (trial <= limit) return 0.0;
  const double slipped = (trial - limit) / k_r;  // plastic rolling angle this step [rad]
  moment *= trial > 0.0 ? limit / trial : 0.0;
  return limit * slipped;
}

}  // namespace rockdem::kernel
