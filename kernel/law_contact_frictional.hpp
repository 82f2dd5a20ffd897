#pragma once
// Cohesionless contact used after debonding and for walls: linear compression-only normal
// spring, incremental tangential spring capped by Coulomb friction.
#include <cmath>

#include "kernel/pair_kinematics.hpp"

namespace rockdem::kernel {

struct FrictionalParams {
  double k_n;                  ///< normal stiffness [N/m]
  double k_T;                  ///< tangential stiffness [N/m]
  double friction;             ///< Coulomb coefficient mu [-]
  double viscous_ratio = 0.0;  ///< normal viscous damping, fraction of critical [-]
};

struct FrictionalResult {
  Vec3 force_on_i;      ///< [N]
  double normal_force;  ///< compressive elastic normal force (>= 0) [N]
  double slip_work;     ///< energy dissipated by sliding in this step [J]
  bool touching;
};

/// overlap = r_i + r_j - distance (sphere-sphere) or r_i - distance (sphere-wall) [m].
/// reduced_mass [kg] as for the bond. shear [m] is the history, reset when the pair separates.
inline FrictionalResult frictional_force(const FrictionalParams& p, const PairKinematics& k,
                                         double overlap, Vec3& shear, double reduced_mass,
                                         double dt) {
  FrictionalResult r{Vec3::Zero(), 0.0, 0.0, false};
  if (overlap <= 0.0) {
    shear.setZero();
    return r;
  }
  r.touching = true;
  update_shear_displacement(shear, k, dt);
  r.normal_force = p.k_n * overlap;
  double normal_total = r.normal_force;
  if (p.viscous_ratio > 0.0)
    normal_total -=
        2.0 * p.viscous_ratio * std::sqrt(reduced_mass * p.k_n) * k.relative_velocity.dot(k.normal);
  if (normal_total < 0.0) normal_total = 0.0;  // damping never makes a contact attract
  const double limit = p.friction * r.normal_force;
  const double trial = p.k_T * shear.norm();
  if (trial > limit) {
    const double scale = trial > 0.0 ? limit / trial : 0.0;
    const Vec3 slipped = shear * (1.0 - scale);
    r.slip_work = limit * slipped.norm();
    shear *= scale;
  }
  r.force_on_i = -normal_total * k.normal + p.k_T * shear;
  return r;
}

}  // namespace rockdem::kernel
