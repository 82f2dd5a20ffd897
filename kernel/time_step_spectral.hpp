#pragma once
// omega_max of the assembled linear system, not a bound on it: the largest eigenvalue of
// M^-1 K by Lanczos iteration, K assembled from the interactions as the contact laws act at
// small displacements. The element estimate (time_step.hpp) bounds omega_max from above, and
// in packings it is 1.5-2x too high (docs/performance.md, "Stability"), which costs steps.
#include <cstdint>
#include <span>
#include <string>

#include "kernel/parallel_ranges.hpp"
#include "kernel/vec.hpp"

namespace rockdem::kernel {

/// One interaction of the linearised system. Its springs act at the contact point on the
/// relative displacement d = u_j - u_i - (arm_i theta_i + arm_j theta_j) x normal, the small-
/// displacement form of PairKinematics::relative_velocity; for ground, u_j = theta_j = 0.
struct LinearInteraction {
  int i = 0;                    ///< first body
  int j = -1;                   ///< second body, or -1 for ground (a wall, a tool, an anchor)
  Vec3 normal = Vec3::UnitX();  ///< unit vector from i towards j (or the ground's contact) [-]
  double arm_i = 0.0;           ///< centre of i to the contact point [m]; 0 acts at the centre
  double arm_j = 0.0;           ///< centre of j to the contact point [m]
  double k_n = 0.0;             ///< along the normal [N/m]
  double k_T = 0.0;             ///< across the normal, at the contact point [N/m]
  /// On the relative rolling, (theta_i - theta_j) across the normal [N m/rad]; 0: none.
  double k_roll = 0.0;
  /// On the relative twist, (theta_i - theta_j) along the normal [N m/rad]; 0: none.
  double k_twist = 0.0;
};

struct SpectralOptions {
  int max_iterations = 60;  ///< Lanczos steps at most, [4, 1000] [-]
  double tolerance = 2e-3;  ///< stop when the top Ritz value's residual is below this fraction
  std::uint64_t seed = 1;   ///< of the start vector; the same state gives the same estimate
  /// Systems of fewer moving bodies or springs than this are estimated on one thread [items],
  /// [0, inf); the estimate's bits do not depend on it (kernel/parallel_ranges.hpp).
  long parallel_threshold = kDefaultParallelThreshold;
  bool IsValid(std::string* error) const;
};

struct SpectralEstimate {
  double omega = 0.0;     ///< sqrt(ritz + residual) [rad/s]: the estimate used
  double ritz = 0.0;      ///< largest Ritz value of M^-1 K [1/s^2]
  double residual = 0.0;  ///< its residual norm [1/s^2]; an eigenvalue lies within it
  int iterations = 0;
};

/// Largest natural frequency of the bodies joined by the interactions. Fixed bodies (fixed[a]
/// != 0) do not move, so they act as ground. Deterministic for the inputs and the seed.
/// Throws std::invalid_argument naming the field if the options are not valid.
SpectralEstimate spectral_max_frequency(std::span<const LinearInteraction> interactions,
                                        std::span<const double> mass,
                                        std::span<const double> inertia,
                                        std::span<const unsigned char> fixed,
                                        const SpectralOptions& options = {});

}  // namespace rockdem::kernel
