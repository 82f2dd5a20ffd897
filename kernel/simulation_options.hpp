#pragma once
// Options of the DEM kernel, with documented defaults and a validation that names the bad
// field (after Ceres's Solver::Options).
#include <string>

#include "kernel/law_bond_brittle.hpp"
#include "kernel/law_flat_joint.hpp"
#include "kernel/parallel_ranges.hpp"
#include "kernel/vec.hpp"

namespace rockdem::kernel {

/// How omega_max of eq. (10) is estimated from the contact mass-spring systems.
enum class TimeStepEstimate {
  /// Default. Each interaction is a mass-spring system whose bodies carry only their share
  /// m/Z (and J/Z) of mass, Z being the body's interaction count. By the element eigenvalue
  /// theorem this bounds the true omega_max of the assembled linear system from above, so
  /// safety <= 1 is stable for bonded elastic packings.
  kElement,
  /// The seed paper's literal estimate: full masses in each pair. Exact for two bodies,
  /// too optimistic (unsafe) for dense packings; kept for comparison studies.
  kPair,
  /// omega_max itself: the largest eigenvalue of the linearised system of the current lists
  /// (bonds, listed contacts touching or not, walls, tools, anchors) by Lanczos iteration
  /// (kernel/time_step_spectral.hpp). Costs a few dozen stiffness products at each neighbour
  /// build; allows a longer step than kElement (docs/performance.md, "Spectral time step").
  kSpectral,
};

/// "element", "pair", "spectral".
const char* time_step_estimate_name(TimeStepEstimate e);
/// The inverse; anything else is kElement (callers check the text against the names first).
TimeStepEstimate parse_time_step_estimate(const std::string& name);

struct SimulationOptions {
  BondBrittleParams bond{0, 0, 0, 0, 0};  ///< k_n [N/m], k_T [N/m], R_n [N], R_T [N]
  double friction = 0.5;  ///< Coulomb coefficient between spheres after debonding [-]
  /// Bonds as flat-joint interfaces (kernel/law_flat_joint.hpp) where elements > 0; the bond's
  /// k_n, k_T, R_n, R_T are then the whole interface's. Default: point bonds.
  FlatJointParams flat_joint;
  /// Rolling friction mu_r of cohesionless sphere-sphere contacts [-]; 0 (default) turns the
  /// rolling resistance off (kernel/law_rolling_resistance.hpp).
  double rolling_friction = 0.0;
  double local_damping = 0.7;  ///< Cundall local non-viscous damping alpha, [0, 1) [-]
  double viscous_damping =
      0.0;  ///< normal viscous contact damping, fraction of critical [0, 1] [-]
  double time_step_safety =
      0.9;  ///< dt = safety * dt_cr (damping included), (0, 10]; > 1 only for studies [-]
  TimeStepEstimate estimate = TimeStepEstimate::kElement;
  /// With kSpectral: neighbour builds per Lanczos estimate, [1, 1000] [-]. Between estimates
  /// the last estimate's ratio to the element bound is kept and applied to the bound of each
  /// build. 1 (default) estimates at every build. The ratio a run met is in its result
  /// (Simulation::spectral_record), so a longer interval can be checked against it.
  int spectral_interval = 1;
  double fixed_time_step = 0.0;    ///< if > 0, used instead of the estimate (stability studies) [s]
  double skin = 0.0;               ///< Verlet skin [m]; 0 means 0.3 x the smallest radius
  bool track_orientation = false;  ///< integrate quaternions as well as the rotation vector
  /// Rebuild the neighbour lists every step instead of only once something has moved half
  /// the skin: for benchmarks measuring what the skin saves; results do not change.
  bool always_rebuild = false;
  /// Evaluate groups of four intact bonds in one AVX register where the CPU has AVX (checked at
  /// run time); false uses two SSE2 registers. Results are identical bit for bit either way
  /// (kernel/bond_lanes_avx.hpp); the switch is for benchmarks comparing the two.
  bool avx_bonds = true;
  /// Evaluate the contacts within reach in SIMD lanes, eight to an AVX group where the CPU has
  /// AVX, else four or two in SSE2 registers; false evaluates them one at a time. Results are
  /// identical bit for bit either way (kernel/law_contact_pair_lanes.hpp); the switch is for
  /// benchmarks measuring what the lanes save.
  bool contact_lanes = true;
  /// Loops over fewer items than this run on one thread [items], [0, inf): the integration, the
  /// contact and bond passes, the pair search and the Lanczos estimate alike
  /// (kernel/parallel_ranges.hpp, where the default's measurement is). Results do not depend
  /// on it; 0 puts every loop on the threads, which tests use on small scenes.
  long parallel_threshold = kDefaultParallelThreshold;
  /// Particles outside this box signal an instability [m]; an empty box disables the check.
  Eigen::AlignedBox3d domain;
  /// If true, a sphere leaving the domain is a fragment thrown off the specimen: it is frozen
  /// (held, zero velocity) and counted instead of stopping the run. The run still stops as
  /// unstable if more than max_escaped_fraction of the spheres escape, or one escapes faster
  /// than escape_speed_limit [m/s], which no quasi-static test produces.
  bool freeze_escaped = false;
  double max_escaped_fraction = 0.01;  ///< [-]
  double escape_speed_limit = 500.0;   ///< [m/s]

  /// Returns true if valid; otherwise false with *error naming the field and its range.
  bool IsValid(std::string* error) const;
};

}  // namespace rockdem::kernel
