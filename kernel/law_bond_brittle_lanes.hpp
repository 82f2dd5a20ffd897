#pragma once
// The brittle bond law (law_bond_brittle.hpp) on several bonds at once, one per SIMD lane
// (D = Double2: two bonds, Double4: four). It repeats sphere_pair_kinematics,
// update_shear_displacement and bond_brittle_force operation for operation, in Eigen's
// evaluation order (squared norms and dot products summed x, y, z left to right), so each
// lane's result is bit for bit the scalar law's: the test BondLaw.LanesMatchScalarBitForBit
// checks it on random bonds. Change both or neither.
#include "kernel/law_bond_brittle.hpp"
#include "kernel/pair_kinematics_lanes.hpp"

namespace rockdem::kernel {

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
  const auto k =
      sphere_pair_kinematics_lanes(in.position_i, in.position_j, in.radius_i, in.radius_j,
                                   in.velocity_i, in.velocity_j, in.spin_i, in.spin_j);
  update_shear_displacement_lanes(shear, k, dt);
  const D zero(0.0);
  const V& normal = k.normal;
  const V& relative_velocity = k.relative_velocity;
  const D distance = k.distance, arm_i = k.arm_i, arm_j = k.arm_j;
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
  // Failure, lane by lane as in the scalar law (the signed envelope R_T + mu_b (0 - F_n)).
  const D compression = zero - normal_force;
  const D shear_strength = D(p.R_T) + D(p.shear_friction) * compression;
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
