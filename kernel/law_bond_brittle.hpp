#pragma once
// Elastic perfectly brittle cohesive bond (seed paper, eqs. 11-15): linear springs k_n, k_T
// until the tensile normal force exceeds R_n or the tangential force exceeds R_T, then the
// bond is gone for good and the pair falls back to frictional contact.
// The kernel evaluates it four bonds at a time through law_bond_brittle_lanes.hpp, which
// repeats it operation for operation: a change here must be made there too (the test
// BondLaw.LanesMatchScalarBitForBit fails until it is).
#include <algorithm>
#include <cmath>

#include "kernel/pair_kinematics.hpp"

namespace rockdem::kernel {

struct BondBrittleParams {
  double k_n;                  ///< normal stiffness [N/m]
  double k_T;                  ///< tangential stiffness [N/m]
  double R_n;                  ///< tensile strength of the bond [N]
  double R_T;                  ///< shear strength of the bond [N]
  double viscous_ratio = 0.0;  ///< normal viscous damping as a fraction of critical [-]
  /// Opt-in Mohr-Coulomb shear strength R_T - shear_friction x F_n, F_n the signed normal
  /// force (positive in tension): compression strengthens the bond and tension weakens it,
  /// down to no shear strength at F_n = R_T / shear_friction, as the envelope of Yade's JCFpm
  /// bonds (Scholtes & Donze 2013). 0, the seed paper's constant R_T [-].
  double shear_friction = 0.0;
};

enum class BondFailure : unsigned char { kNone = 0, kTensile = 1, kShear = 2 };

struct BondResult {
  Vec3 force_on_i;      ///< total force on body i (body j gets the opposite) [N]
  double normal_force;  ///< elastic normal force, positive in tension [N]
  double shear_force;   ///< |F_T| [N]
  BondFailure failure;
};

/// rest_length: centre distance at bonding [m]; shear: tangential displacement u_T [m],
/// updated in place; reduced_mass: m_i m_j/(m_i+m_j) [kg], used only for viscous damping.
inline BondResult bond_brittle_force(const BondBrittleParams& p, const PairKinematics& k,
                                     double rest_length, Vec3& shear, double reduced_mass,
                                     double dt) {
  update_shear_displacement(shear, k, dt);
  BondResult r;
  const double u_n = k.distance - rest_length;  // eq. 12, positive when stretched
  r.normal_force = p.k_n * u_n;
  const Vec3 shear_force = p.k_T * shear;  // eq. 13, acts on i towards j's motion
  r.shear_force = shear_force.norm();
  double normal_total = r.normal_force;
  if (p.viscous_ratio > 0.0)
    normal_total +=
        2.0 * p.viscous_ratio * std::sqrt(reduced_mass * p.k_n) * k.relative_velocity.dot(k.normal);
  r.force_on_i = normal_total * k.normal + shear_force;
  if (r.normal_force > p.R_n)
    r.failure = BondFailure::kTensile;  // eq. 14
  else if (r.shear_force > p.R_T + p.shear_friction * (0.0 - r.normal_force))
    r.failure = BondFailure::kShear;  // eq. 15, with the signed Mohr-Coulomb envelope
  else
    r.failure = BondFailure::kNone;
  return r;
}

/// Elastic energy stored in a bond [J].
inline double bond_brittle_energy(const BondBrittleParams& p, double u_n, const Vec3& shear) {
  return 0.5 * p.k_n * u_n * u_n + 0.5 * p.k_T * shear.squaredNorm();
}

}  // namespace rockdem::kernel
