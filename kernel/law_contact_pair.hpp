#pragma once
// One cohesionless sphere-sphere contact as the kernel evaluates it each step: the pair's
// geometry, the frictional law on the overlap below its reach, the torques of the contact
// force about both centres and, where the rock has rolling resistance, the rolling moment.
// Simulation::compute_contact_forces calls it for the contacts it does not group into SIMD
// lanes (law_contact_pair_lanes.hpp repeats it lane by lane, bit for bit).
#include "kernel/law_contact_frictional.hpp"
#include "kernel/law_rolling_resistance.hpp"
#include "kernel/pair_kinematics.hpp"

namespace rockdem::kernel {

/// The two spheres of a contact: positions [m], radii [m], velocities [m/s], spins [rad/s],
/// masses [kg].
struct ContactPairBodies {
  Vec3 position_i, position_j;
  double radius_i, radius_j;
  Vec3 velocity_i, velocity_j, spin_i, spin_j;
  double mass_i, mass_j;
};

struct ContactPairResult {
  Vec3 force_on_i;  ///< [N]
  Vec3 torque_i;    ///< on i, about its centre [N m]
  Vec3 torque_j;    ///< on j, about its centre [N m]
  double work;      ///< dissipated by sliding and plastic rolling this step [J]
};

/// `reach` is the centre distance below which the pair pushes apart [m]; `shear` [m] and
/// `moment` (the rolling moment on i [N m]) are the pair's histories, updated in place. With
/// rolling.coefficient = 0 the moment is neither read nor written.
inline ContactPairResult contact_pair_force(const FrictionalParams& law,
                                            const RollingParams& rolling,
                                            const ContactPairBodies& b, double reach, Vec3& shear,
                                            Vec3& moment, double dt) {
  const auto k = sphere_pair_kinematics(b.position_i, b.position_j, b.radius_i, b.radius_j,
                                        b.velocity_i, b.velocity_j, b.spin_i, b.spin_j);
  const double m = b.mass_i * b.mass_j / (b.mass_i + b.mass_j);
  const auto r = frictional_force(law, k, reach - k.distance, shear, m, dt);
  ContactPairResult out;
  out.work = r.slip_work;
  const Vec3 lever = k.normal.cross(r.force_on_i);
  out.force_on_i = r.force_on_i;
  out.torque_i = k.arm_i * lever;
  out.torque_j = k.arm_j * lever;
  if (rolling.coefficient > 0.0) {
    if (!r.touching) {
      moment.setZero();
      return out;
    }
    out.work += rolling_resistance(rolling, k.normal, b.spin_i, b.spin_j, b.radius_i, b.radius_j,
                                   r.normal_force, moment, dt);
    out.torque_i += moment;
    out.torque_j -= moment;
  }
  return out;
}

}  // namespace rockdem::kernel
