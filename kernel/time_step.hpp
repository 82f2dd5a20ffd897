#pragma once
// Critical time step of the central-difference scheme (seed paper eqs. 9-10):
// dt_cr = 2 / omega_max, omega_max from the mass-spring systems of the interactions.
#include <span>

#include "kernel/simulation_options.hpp"

namespace rockdem::kernel {

struct InteractionStiffness {
  int i;              ///< first body
  int j;              ///< second body, or -1 for a wall (infinite mass)
  double k_n;         ///< normal stiffness [N/m]
  double k_T;         ///< tangential stiffness [N/m]
  double arm_i;       ///< lever from i's centre to the contact point [m]
  double arm_j = 0;   ///< the same for j [m]
  double k_roll = 0;  ///< rolling spring on the relative rotation (bending) [N m/rad]
};

/// Highest natural frequency of one interaction [rad/s]. Masses m [kg] and inertias J [kg m^2]
/// are those the bodies lend to this interaction, arms a [m] the lever to the contact point:
/// r (r_i + r_j + g)/(r_i + r_j) for a pair bonded across a gap g, longer than the radius.
/// Normal mode: k_n (1/m_i + 1/m_j). Tangential modes: the shear spring acts on
/// b = u_j - u_i - a_i theta_i - a_j theta_j and the rolling spring k_roll on
/// c = theta_i - theta_j; the nonzero eigenvalues of M^-1 (k_T b b' + k_roll c c') are those of
/// the 2 x 2 matrix [k_T b'M^-1 b, sqrt(k_T k_roll) b'M^-1 c; ., k_roll c'M^-1 c], with
/// b'M^-1 b = 1/m_i + 1/m_j + a_i^2/J_i + a_j^2/J_j, c'M^-1 c = 1/J_i + 1/J_j and
/// b'M^-1 c = a_j/J_j - a_i/J_i. The modes are orthogonal, so this is exact for one pair.
double interaction_frequency(double k_n, double k_T, double mi, double Ji, double ai, double mj,
                             double Jj, double aj, double k_roll = 0.0);

/// omega_max estimate over all interactions [rad/s]; counts Z per body from the list itself.
double estimate_max_frequency(std::span<const InteractionStiffness> interactions,
                              std::span<const double> mass, std::span<const double> inertia,
                              TimeStepEstimate estimate);

/// dt_cr [s] for omega_max [rad/s], normal viscous damping ratio xi and Cundall local damping
/// alpha: 2/omega (sqrt(1 + xi^2) - xi) / sqrt(1 + alpha). The first factor is the limit of
/// the viscously damped central difference. Local damping adds alpha |f| along the force
/// whenever the force opposes the motion, so over those half-cycles the spring acts as
/// (1 + alpha) k: measured on a bonded pair, the limit is dt_cr / sqrt(1 + alpha) to 0.01 for
/// alpha = 0.3, 0.7, 0.9 and k_T/k_n = 0.01 to 1 (tests/test_time_step.cpp).
double critical_time_step(double omega_max, double viscous_ratio, double local_damping = 0.0);

}  // namespace rockdem::kernel
