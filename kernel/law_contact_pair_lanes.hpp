#pragma once
// contact_pair_force (law_contact_pair.hpp) on several contacts at once, one per SIMD lane
// (D = Double2, Double4 or avx::DoubleAvx8). It repeats sphere_pair_kinematics,
// frictional_force, the torques and rolling_resistance operation for operation, the scalar
// branches written as selects, so each lane gives the scalar function's bits:
// ContactLaw.LanesMatchScalarBitForBit checks it on random contacts. Change both or neither.
// One difference, irrelevant to a run: a NaN overlap counts as apart here and as touching there.
// Why: in a rock with slit interfaces or many broken bonds the contacts outnumber the bonds, and
// one contact at a time leaves the core waiting on the latency of its square roots and
// divisions (docs/performance.md, "Stop 34").
#include "kernel/law_contact_pair.hpp"
#include "kernel/pair_kinematics_lanes.hpp"

namespace rockdem::kernel {

/// The contacts' inputs, one contact per lane (ContactPairBodies and the reach).
template <class D>
struct ContactLanesInput {
  LaneVec3<D> position_i, position_j, velocity_i, velocity_j, spin_i, spin_j;
  D radius_i, radius_j, mass_i, mass_j, reach;
};

template <class D>
struct ContactLanesResult {
  LaneVec3<D> force_on_i, torque_i, torque_j;
  D work;
};

/// rolling_resistance, one contact per lane, for the lanes in contact (the caller keeps the
/// others' moment at zero); returns the plastic rolling work and updates `moment`.
template <class D>
[[gnu::always_inline]] inline D rolling_resistance_lanes(const RollingParams& p,
                                                         const PairKinematicsLanes<D>& k,
                                                         const ContactLanesInput<D>& in,
                                                         D normal_force, LaneVec3<D>& moment,
                                                         double dt) {
  using V = LaneVec3<D>;
  const D zero(0.0), one(1.0);
  const D radius = in.radius_i * in.radius_j / (in.radius_i + in.radius_j);
  const D length = sqrt(dot(moment, moment));
  V planar = moment - dot(moment, k.normal) * k.normal;
  const D projected = sqrt(dot(planar, planar));
  const auto rescale = projected > zero;
  planar = select(rescale, (length / select(rescale, projected, one)) * planar, planar);
  moment = select(length > zero, planar, moment);
  const V relative = in.spin_i - in.spin_j;
  const V rolling = relative - dot(relative, k.normal) * k.normal;
  const D k_r = D(p.k_T) * radius * radius;
  moment = moment - (k_r * D(dt)) * rolling;
  const D limit = D(p.coefficient) * radius * select(zero < normal_force, normal_force, zero);
  const D trial = sqrt(dot(moment, moment));
  const auto slides = trial > limit;
  const D slipped = (trial - limit) / k_r;
  moment = select(slides, (limit / select(slides, trial, one)) * moment, moment);
  return select(slides, limit * slipped, zero);
}

/// contact_pair_force for one contact per lane; `shear` and `moment` are updated as the scalar
/// function updates them.
template <class D>
[[gnu::always_inline]] inline ContactLanesResult<D> contact_pair_force_lanes(
    const FrictionalParams& law, const RollingParams& rolling, const ContactLanesInput<D>& in,
    LaneVec3<D>& shear, LaneVec3<D>& moment, double dt) {
  using V = LaneVec3<D>;
  const D zero(0.0), one(1.0);
  const V nothing{zero, zero, zero};
  const auto k =
      sphere_pair_kinematics_lanes(in.position_i, in.position_j, in.radius_i, in.radius_j,
                                   in.velocity_i, in.velocity_j, in.spin_i, in.spin_j);
  // frictional_force: apart lanes end with no force and no shear history.
  const D overlap = in.reach - k.distance;
  const auto touching = overlap > zero;
  V moved = shear;
  update_shear_displacement_lanes(moved, k, dt);
  const D normal_force = D(law.k_n) * overlap;
  D normal_total = normal_force;
  if (law.viscous_ratio > 0.0) {
    const D m = in.mass_i * in.mass_j / (in.mass_i + in.mass_j);
    normal_total = normal_total - D(2.0 * law.viscous_ratio) * sqrt(m * D(law.k_n)) *
                                      dot(k.relative_velocity, k.normal);
  }
  normal_total = select(normal_total < zero, zero, normal_total);
  const D limit = D(law.friction) * normal_force;
  const D trial = D(law.k_T) * sqrt(dot(moved, moved));
  const auto slides = trial > limit;
  const D scale = limit / select(slides, trial, one);
  const V slipped = (one - scale) * moved;
  D work = select(slides, limit * sqrt(dot(slipped, slipped)), zero);
  moved = select(slides, scale * moved, moved);
  const V force = (D(-1.0) * normal_total) * k.normal + D(law.k_T) * moved;
  ContactLanesResult<D> r;
  r.force_on_i = select(touching, force, nothing);
  shear = select(touching, moved, nothing);
  r.work = select(touching, work, zero);
  // The torques of the contact force, then the rolling moment where the pair touches.
  const V lever = cross(k.normal, r.force_on_i);
  r.torque_i = k.arm_i * lever;
  r.torque_j = k.arm_j * lever;
  if (rolling.coefficient > 0.0) {
    V rolled = moment;
    const D rolling_work = rolling_resistance_lanes(rolling, k, in, normal_force, rolled, dt);
    moment = select(touching, rolled, nothing);
    r.work = select(touching, r.work + rolling_work, r.work);
    r.torque_i = select(touching, r.torque_i + rolled, r.torque_i);
    r.torque_j = select(touching, r.torque_j - rolled, r.torque_j);
  }
  return r;
}

}  // namespace rockdem::kernel
