#pragma once
// Critical time step of the central-difference scheme (seed paper eqs. 9-10):
// dt_cr = 2 / omega_max, omega_max from the mass-spring systems of the interactions.
#include <span>

#include "kernel/simulation_options.hpp"

namespace rockdem::kernel {

struct InteractionStiffness {
  int i;       ///< first body
  int j;       ///< second body, or -1 for a wall (infinite mass)
  double k_n;  ///< normal stiffness [N/m]
  double k_T;  ///< tangential stiffness [N/m]
};

/// Highest natural frequency of one interaction [rad/s]. Masses m [kg] and inertias J [kg m^2]
/// are those the bodies lend to this interaction, arms r [m] the lever to the contact point.
/// Normal mode: k_n (1/m_i + 1/m_j); tangential mode, rotations included:
/// k_T (1/m_i + 1/m_j + r_i^2/J_i + r_j^2/J_j). The modes are orthogonal, so these are exact.
double interaction_frequency(double k_n, double k_T, double mi, double Ji, double ri, double mj,
                             double Jj, double rj);

/// omega_max estimate over all interactions [rad/s]; counts Z per body from the list itself.
double estimate_max_frequency(std::span<const InteractionStiffness> interactions,
                              std::span<const double> mass, std::span<const double> inertia,
                              std::span<const double> radius, TimeStepEstimate estimate);

/// dt_cr [s] for omega_max [rad/s], normal viscous damping ratio xi and Cundall local damping
/// alpha: 2/omega (sqrt(1 + xi^2) - xi) / sqrt(1 + alpha). The first factor is the limit of
/// the viscously damped central difference. Local damping adds alpha |f| along the force
/// whenever the force opposes the motion, so over those half-cycles the spring acts as
/// (1 + alpha) k: measured on a bonded pair, the limit is dt_cr / sqrt(1 + alpha) to 0.01 for
/// alpha = 0.3, 0.7, 0.9 and k_T/k_n = 0.01 to 1 (tests/test_time_step.cpp).
double critical_time_step(double omega_max, double viscous_ratio, double local_damping = 0.0);

}  // namespace rockdem::kernel
