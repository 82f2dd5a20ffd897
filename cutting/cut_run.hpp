#pragma once
// Runs a cutting scene pass by pass and measures the three force components, the energy, the
// broken bonds and the chips.
#include <string>
#include <vector>

#include "cutting/chips.hpp"
#include "cutting/cut_config.hpp"
#include "cutting/damage_zone.hpp"
#include "kernel/simulation.hpp"

namespace rockdem::cutting {

/// Mean over a stretch of steps of the force of the rock on the tool in the pass's frame [N].
struct ForceSample {
  int pass = 0;
  double time = 0;                             ///< [s]
  double travel = 0;                           ///< tip travel in this pass [m]
  kernel::Vec3 mean = kernel::Vec3::Zero();    ///< (cutting, normal, side) [N]
  kernel::Vec3 max = kernel::Vec3::Zero();     ///< largest single-step values [N]
  kernel::Vec3 moment = kernel::Vec3::Zero();  ///< mean moment about the pivot, world x y z [N m]
  int touching = 0;
  int broken = 0;     ///< bonds broken since the start
  double asleep = 0;  ///< fraction of spheres asleep [-]
};

/// Statistics of every step in the steady part of a pass.
struct ForceStats {
  kernel::Vec3 mean = kernel::Vec3::Zero(), std = kernel::Vec3::Zero();
  kernel::Vec3 peak = kernel::Vec3::Zero();
  long steps = 0;
};

struct PassResult {
  double y = 0;       ///< track [m]
  double travel = 0;  ///< [m]
  ForceStats steady;
  kernel::Vec3 steady_moment = kernel::Vec3::Zero();  ///< mean moment about the pivot [N m]
  double work = 0;             ///< work of the tool on the rock in this pass [J]
  int broken = 0;              ///< bonds broken in this pass
  double detached_volume = 0;  ///< rock volume detached in this pass [m^3]
};

struct CutResult {
  std::vector<ForceSample> samples;
  std::vector<PassResult> passes;
  ChipReport chips;
  DamageZone damage;  ///< where the bonds broke, against the held layers
  kernel::EnergyBudget energy;
  int particles = 0, bonds = 0, fixed = 0, tool_facets = 0;
  int anchored = 0;    ///< spheres of the absorbing boundary
  int slit_pairs = 0;  ///< of `bonds` (pairs installed), those installed slit
  double mean_radius = 0, solid_fraction = 0;
  double bulk_coordination = 0;             ///< of the block packing (calibrate::PackingReport) [-]
  double held_layer = 0, bottom_layer = 0;  ///< held side/far-end and bottom layers [m]
  int tensile = 0, shear = 0, escaped = 0;
  int swept = 0;  ///< chip and debris spheres swept away between passes
  long steps = 0;
  double dt = 0, dt_critical = 0;
  double wall_seconds = 0, setup_seconds = 0;
  double mean_awake_fraction = 1.0;  ///< average over the run [-]
  /// Lanczos estimates of the time step this invocation, and their ratios to the element
  /// bound (0 with another estimate).
  kernel::Simulation::SpectralRecord spectral;
  /// Wall time in each kernel pass, and of the whole stepping loop, this invocation only
  /// (not before a restart) [s].
  kernel::PassSeconds pass_seconds;
  double loop_seconds = 0;
  double specific_energy = 0;  ///< tool work / detached rock volume [J/m^3]
  /// Deepest sphere overlap in the tool over the whole run (restarts included), a fraction of
  /// that sphere's radius [-]; the run stops past the tool's overlap_limit.
  double deepest_tool_overlap = 0;
  std::vector<std::pair<double, std::vector<std::string>>> snapshots;  ///< time, xdmf files
  int checkpoints = 0;     ///< written by this invocation
  bool restarted = false;  ///< continued from a checkpoint
};

/// Where a run writes besides its result, and where it may resume from.
struct CutRunFiles {
  std::string snapshot_base;  ///< path prefix for HDF5/XDMF states ("" for none)
  std::string checkpoint;     ///< HDF5 checkpoint written along the run ("" for none)
  std::string restart;        ///< checkpoint to continue from ("" to start afresh)
  std::string input_hash;     ///< of the case's inputs; a restart must match it
};

/// Runs the case; continued from files.restart, it ends with the same result, bit for bit, as
/// a run that was never interrupted (same inputs and thread count). Throws io::InputError if
/// the checkpoint is unreadable or from other inputs.
CutResult run_cut(const CutConfig& c, const CutRunFiles& files);

/// Checks, before anything is written, that files.restart is a checkpoint of these inputs.
void check_restart(const CutConfig& c, const CutRunFiles& files);

}  // namespace rockdem::cutting
