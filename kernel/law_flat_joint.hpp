#pragma once
// Flat-joint bond (Potyondy 2012, "A flat-jointed bonded-particle material for hard rock"): the
// pair is joined by a notional disc-shaped interface of radius R = lambda min(r_i, r_j) in the
// contact plane, divided into N sectors (elements). Each element is a pair of springs at its
// centroid x_e, with k_n / N and k_T / N, so the intact interface has the point bond's normal
// and shear stiffness and in addition a bending stiffness (k_n rho^2 / 2 for N >= 3) and a
// twisting stiffness (k_T rho^2), rho = |x_e|. An element breaks on its own, in tension when its
// normal force exceeds R_n / N, in shear when its shear force exceeds R_T / N - mu_b F_e (the
// signed Mohr-Coulomb envelope of law_bond_brittle.hpp). A broken (or slit) element bears
// compression only and slides at the Coulomb limit mu |F_e|, so a partly broken interface
// still resists the relative rolling of the pair through the normal forces of its elements
// and carries shear through friction: the behaviour that lets flat-jointed materials reach
// the high sigma_c / sigma_t of hard rocks.
//
// The element forces follow from the pair's state in closed form: the opening of element e is
// delta_e = u_n + n . (theta x x_e), with u_n the stretch of the centre distance and theta the
// relative rotation of j against i across the normal, accumulated since bonding; its shear
// displacement is updated incrementally, with the relative twist adding (w_j - w_i).n dt
// (n x x_e). Both are kept in the interface's own frame, which turns with the pair (as the
// point bond's shear does), so that each element costs a few multiplications a step.
#include <array>
#include <cmath>

#include "kernel/law_bond_brittle.hpp"
#include "kernel/pair_kinematics.hpp"

namespace rockdem::kernel {

constexpr int kMaxFlatJointElements = 8;

struct FlatJointParams {
  /// Elements of each interface, [3, 8]; 0 (default) bonds pairs by the point bond of
  /// law_bond_brittle.hpp instead [-].
  int elements = 0;
  /// Interface radius over the smaller radius of the pair, (0, 1] [-].
  double radius_factor = 1.0;
};

/// Centroid distance of a sector of angle 2 pi / N of a disc of radius R [m].
inline double flat_joint_centroid(double interface_radius, int elements) {
  const double half = M_PI / elements;
  return 2.0 * interface_radius * std::sin(half) / (3.0 * half);
}

/// The persistent state of one interface, in its own frame: e1 = `axis` and e2 = n x e1 span the
/// contact plane and turn with the pair, so the stored components need no projection.
struct FlatJointState {
  Vec3 axis = Vec3::Zero();  ///< unit vector e1 in the contact plane: element 0's side
  /// Relative rotation of j against i across the normal, along e1 and e2 [rad].
  std::array<double, 2> bend{};
  /// Each element's tangential displacement u_T along e1 and e2 [m].
  std::array<double, 2 * kMaxFlatJointElements> shear{};
  std::array<unsigned char, kMaxFlatJointElements> broken{};  ///< 1: broken or slit
  /// Elements still bonded among the first `elements` [-].
  int bonded(int elements) const {
    int n = 0;
    for (int e = 0; e < elements; ++e) n += broken[e] == 0;
    return n;
  }
};

/// A unit vector perpendicular to n (the element frame's start at bonding).
inline Vec3 any_perpendicular(const Vec3& n) {
  const Vec3 t = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return (t - t.dot(n) * n).normalized();
}

struct FlatJointResult {
  Vec3 force_on_i = Vec3::Zero();   ///< total force on i (j gets the opposite) [N]
  Vec3 moment_on_i = Vec3::Zero();  ///< moment on i about the contact point (j: opposite) [N m]
  int broken_now = 0;               ///< elements that broke this step
  BondFailure last_failure = BondFailure::kNone;  ///< how the last of them broke
  double released = 0.0;   ///< elastic energy released by this step's breaks [J]
  double slip_work = 0.0;  ///< dissipated by the sliding of broken elements [J]
};

/// cos and sin of element e's angle 2 pi (e + 1/2) / N, tabulated once for every N.
struct FlatJointAngles {
  double cos[kMaxFlatJointElements + 1][kMaxFlatJointElements] = {};
  double sin[kMaxFlatJointElements + 1][kMaxFlatJointElements] = {};
  FlatJointAngles() {
    for (int n = 1; n <= kMaxFlatJointElements; ++n)
      for (int e = 0; e < n; ++e) {
        cos[n][e] = std::cos(2.0 * M_PI * (e + 0.5) / n);
        sin[n][e] = std::sin(2.0 * M_PI * (e + 0.5) / n);
      }
  }
};

inline const FlatJointAngles& flat_joint_angles() {
  static const FlatJointAngles table;
  return table;
}

/// Opening of element e at centre-distance stretch u_n [m]: x_e = rho (cos a e1 + sin a e2),
/// so n . (theta x x_e) = rho (theta_1 sin a - theta_2 cos a).
inline double flat_joint_opening(const FlatJointState& s, double u_n, double rho, int e,
                                 int elements) {
  const auto& a = flat_joint_angles();
  return u_n + rho * (s.bend[0] * a.sin[elements][e] - s.bend[1] * a.cos[elements][e]);
}

/// Turns the interface frame into the current contact plane (projected, back to unit length)
/// and with the pair's mean spin about the normal, as update_shear_displacement turns u_T.
inline void turn_frame(Vec3& axis, const PairKinematics& k, double dt) {
  axis -= axis.dot(k.normal) * k.normal;
  axis += (k.twist_rate * dt) * k.normal.cross(axis);
  const double length = axis.norm();
  axis = length > 0.5 ? Vec3(axis / length) : any_perpendicular(k.normal);
}

/// One step of the interface: updates `s` (frame, rotation, element shears, breaks) and returns
/// the forces. wi, wj: angular velocities [rad/s]; rest_length: centre distance at bonding [m];
/// rho: element centroid distance (flat_joint_centroid) [m]; friction: Coulomb coefficient of
/// broken elements [-]; reduced_mass [kg] for the viscous normal damping.
inline FlatJointResult flat_joint_force(const BondBrittleParams& p, double friction, int elements,
                                        double rho, const PairKinematics& k, const Vec3& wi,
                                        const Vec3& wj, double rest_length, FlatJointState& s,
                                        double reduced_mass, double dt) {
  const Vec3& n = k.normal;
  turn_frame(s.axis, k, dt);
  const Vec3 e1 = s.axis, e2 = n.cross(e1);
  const Vec3 spin = wj - wi;
  const double twist = spin.dot(n) * dt;
  s.bend[0] += spin.dot(e1) * dt;
  s.bend[1] += spin.dot(e2) * dt;
  const double slide_1 = k.relative_velocity.dot(e1) * dt,
               slide_2 = k.relative_velocity.dot(e2) * dt;
  const double u_n = k.distance - rest_length;
  const double k_e = p.k_n / elements, k_s = p.k_T / elements;
  const double tensile = p.R_n / elements, cohesion = p.R_T / elements;
  const auto& angles = flat_joint_angles();
  FlatJointResult r;
  double normal_sum = 0.0, f1_sum = 0.0, f2_sum = 0.0, m1 = 0.0, m2 = 0.0, m_n = 0.0;
  for (int e = 0; e < elements; ++e) {
    const double c = angles.cos[elements][e], sn = angles.sin[elements][e];
    double& s1 = s.shear[2 * e];
    double& s2 = s.shear[2 * e + 1];
    // The relative twist moves element e along n x x_e = rho (cos a e2 - sin a e1).
    s1 += slide_1 - twist * rho * sn;
    s2 += slide_2 + twist * rho * c;
    const double opening = flat_joint_opening(s, u_n, rho, e, elements);
    double normal = k_e * opening;  // positive in tension
    const double shear_squared = s1 * s1 + s2 * s2;
    if (!s.broken[e]) {
      const double strength = cohesion + p.shear_friction * (0.0 - normal);
      BondFailure failure = BondFailure::kNone;
      if (normal > tensile)
        failure = BondFailure::kTensile;
      else if (strength < 0.0 || k_s * k_s * shear_squared > strength * strength)
        failure = BondFailure::kShear;
      if (failure != BondFailure::kNone) {
        const double before = 0.5 * normal * opening + 0.5 * k_s * shear_squared;
        s.broken[e] = 1;
        ++r.broken_now;
        r.last_failure = failure;
        normal = std::min(0.0, normal);
        const double limit = friction * -normal, trial = k_s * std::sqrt(shear_squared);
        if (trial > limit) {
          const double keep = trial > 0.0 ? limit / trial : 0.0;
          s1 *= keep, s2 *= keep;
        }
        r.released += before - 0.5 * normal * opening - 0.5 * k_s * (s1 * s1 + s2 * s2);
      }
    } else {
      normal = std::min(0.0, normal);
      const double limit = friction * -normal;
      if (k_s * k_s * shear_squared > limit * limit) {
        const double trial = k_s * std::sqrt(shear_squared);
        r.slip_work += limit * (trial - limit) / k_s;
        const double keep = limit / trial;
        s1 *= keep, s2 *= keep;
      }
    }
    const double f1 = k_s * s1, f2 = k_s * s2;
    normal_sum += normal;
    f1_sum += f1;
    f2_sum += f2;
    // x_e x (normal n + f1 e1 + f2 e2), x_e = rho (c e1 + sn e2): e1 x n = -e2, e2 x n = e1.
    m1 += rho * sn * normal;
    m2 -= rho * c * normal;
    m_n += rho * (c * f2 - sn * f1);
  }
  r.force_on_i = normal_sum * n + f1_sum * e1 + f2_sum * e2;
  r.moment_on_i = m1 * e1 + m2 * e2 + m_n * n;
  if (p.viscous_ratio > 0.0)
    r.force_on_i +=
        2.0 * p.viscous_ratio * std::sqrt(reduced_mass * p.k_n) * k.relative_velocity.dot(n) * n;
  return r;
}

/// The intact interface's springs on the relative rotation: bending k_n rho^2 / 2 about any
/// in-plane axis (N >= 3 elements on a ring), twisting k_T rho^2 about the normal [N m/rad].
struct FlatJointRotationalStiffness {
  double bending, twisting;
};
inline FlatJointRotationalStiffness flat_joint_rotational_stiffness(const BondBrittleParams& p,
                                                                    double rho) {
  return {0.5 * p.k_n * rho * rho, p.k_T * rho * rho};
}

/// Elastic energy held by the interface at centre-distance stretch u_n [m] [J].
inline double flat_joint_energy(const BondBrittleParams& p, int elements, double rho, double u_n,
                                const FlatJointState& s) {
  const double k_e = p.k_n / elements, k_s = p.k_T / elements;
  double energy = 0.0;
  for (int e = 0; e < elements; ++e) {
    double opening = flat_joint_opening(s, u_n, rho, e, elements);
    if (s.broken[e]) opening = std::min(0.0, opening);
    const double s1 = s.shear[2 * e], s2 = s.shear[2 * e + 1];
    energy += 0.5 * k_e * opening * opening + 0.5 * k_s * (s1 * s1 + s2 * s2);
  }
  return energy;
}

}  // namespace rockdem::kernel
