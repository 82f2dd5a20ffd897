#pragma once
// Configuration of a cutting scene (`rockdem cut CASE.yaml`): the rock (a calibrated
// PARAMS.yaml, optionally rescaled to another particle size), the block, the tool, its motion,
// and what to record. Every key, unit, default and range is in docs/cutting.md.
#include <string>
#include <vector>

#include "calibrate/lab_config.hpp"
#include "io/config_node.hpp"
#include "kernel/tool_shapes.hpp"

namespace rockdem::cutting {

enum class ToolKind { kPick, kDisc, kStl };
enum class MotionKind { kLinear, kDrum, kRolling };

struct RockConfig {
  calibrate::MaterialConfig material;  ///< at the block's radius (rescaled if asked)
  std::string params_file;             ///< where it came from ("" if inline)
  double calibrated_radius = 0;        ///< radius the material was calibrated at [m]
  double radius = 0;                   ///< mean particle radius of the block [m]
  double radius_ratio = 1.5;           ///< [-]
  double bond_gap = 0.1;               ///< [-]
  double slit_fraction = 0.0;          ///< bonded pairs installed as slit interfaces [-]
  double local_damping = 0.7;          ///< [-]
  double time_step_safety = 0.9;       ///< [-]
  /// The calibration's (element for a file without time_step.estimate, or inline material);
  /// a case's time_step.estimate overrides it.
  kernel::TimeStepEstimate time_step_estimate = kernel::TimeStepEstimate::kElement;
  /// time_step.spectral_interval: neighbour builds per Lanczos estimate with the spectral
  /// estimate (kernel::SimulationOptions::spectral_interval) [-].
  int spectral_interval = 1;
  /// The rock's strengths for the analytical models [Pa]: the calibrated specimens' verified
  /// means (what this DEM rock really has) and the laboratory targets; 0 where unknown.
  double sigma_c = 0, sigma_t = 0, target_sigma_c = 0, target_sigma_t = 0;
  /// The rock's elastic constants for the absorbing boundary: the verified means of the
  /// calibrated specimens (what the waves in this DEM rock see); 0 where unknown.
  double youngs_modulus = 0;  ///< [Pa]
  double poisson_ratio = 0;   ///< [-]
  std::string rock_name;
};

/// What the block's boundary layers (bottom, sides, far end) do.
enum class BlockBoundary {
  kHeld,       ///< held in place: rigid, every wave reflected
  kAbsorbing,  ///< viscoelastic: tied by springs and dashpots (kernel/law_viscoelastic_boundary)
};

struct BlockConfig {
  double length = 0;         ///< along the cut (x) [m]
  double width = 0;          ///< across the cut (y) [m]
  double height = 0;         ///< depth (z); the free top surface is at z = height [m]
  std::uint64_t seed = 1;    ///< packing seed
  double fixed_layer = 2.0;  ///< held layer at the bottom, the sides and the far end, in mean
                             ///< particle diameters [-]
  bool hold_sides = true;    ///< false: only the bottom and the far end are held (to show
                             ///< the choice's effect)
  /// Held bottom layer's thickness [m]; 0: fixed_layer diameters like the other layers. A
  /// thicker one puts the held bottom higher in the same packing, so that two bottoms can be
  /// compared on identical rock above them (docs/cutting.md, "Stop 24").
  double bottom_layer = 0;
  BlockBoundary boundary = BlockBoundary::kHeld;  ///< what the layers do
  /// Solid fraction of the block's random packing, walls included, [0.3, 0.66] [-]. The bulk
  /// of a thinner block is denser at the same value (docs/laboratory.md, "The bulk of a
  /// packing"); a taller block matches a thinner one's bulk at a higher value.
  double solid_fraction = 0.61;
  /// The held bottom's thickness given the other layers' thickness `layer` [m].
  double bottom_thickness(double layer) const { return bottom_layer > 0.0 ? bottom_layer : layer; }
};

/// Upper bound of `tool.stiffness_ratio` [-]. The critical time step falls as one over the root
/// of the tool's stiffness, so a 1000x tool already costs about 32x the steps.
inline constexpr double kMaxToolStiffnessRatio = 1000.0;

struct ToolConfig {
  ToolKind kind = ToolKind::kPick;
  kernel::PickShape pick;
  kernel::DiscShape disc;
  std::string stl_file;           ///< kStl: surface mesh; its tip (lowest point) leads the cut
  double stl_scale = 1e-3;        ///< kStl: metres per file unit [m]
  kernel::TriangleMesh stl_mesh;  ///< kStl: the file's mesh, read and checked with the config [m]
  double friction = 0.3;          ///< tool-rock Coulomb coefficient [-]
  /// Tool-sphere normal stiffness [N/m]: `tool.stiffness`, or `tool.stiffness_ratio` [-] times
  /// the rock's k_n at the case's radius (default 1, in (0, kMaxToolStiffnessRatio]).
  double stiffness = 0;
  /// Deepest sphere overlap the run tolerates, a fraction of the sphere's radius [-], (0, 1].
  double overlap_limit = 0.5;
};

struct MotionConfig {
  MotionKind kind = MotionKind::kLinear;
  double speed = 1.0;          ///< linear: cutting speed; drum: tip speed; rolling: travel [m/s]
  double depth = 0;            ///< depth of cut (pick) or penetration (disc) [m]
  double attack_angle = 0.87;  ///< pick axis to the cutting direction (50 deg) [rad]
  double tilt_angle = 0.0;     ///< pick skew about the surface normal [rad]
  double drum_radius = 0.3;    ///< drum: radius of the tip circle [m]
  double traverse = 0.0;       ///< drum: speed of the drum centre along the cut (+x) [m/s]
  bool free_rolling = false;   ///< rolling: spin from the contact moment instead of v / R
  double bearing_moment = 0;   ///< rolling, free: resisting moment of the bearing [N m]
  double travel = 0;           ///< tip travel along the cut; default: the block length [m]
  /// Distance between passes [m]; with one pass, only the value the CSM model is given.
  double spacing = 0;
  std::vector<double> tracks{0.0};  ///< y of each pass [m] (motion.passes, motion.spacing)
  double steady_from = 0.3;         ///< forces are averaged from this fraction of the travel [-]
  double steady_to = 0.9;           ///< ... to this one [-]
};

struct SleepConfig {
  bool enabled = true;  ///< far-field spheres sleep (see kernel Simulation::set_awake)
  double distance = 0;  ///< awake within this distance of the tool [m]; default 4 depths
};

struct CutOutputConfig {
  int samples = 1000;  ///< force-history rows [-]
  int snapshots = 6;   ///< HDF5 + XDMF states along the cut [-]; 0: none
  bool plot = true;    ///< PNG plots
  /// Wall-clock time between HDF5 checkpoints (RESULT_checkpoint.h5, for --restart) [s];
  /// 0: none on a timer.
  double checkpoint_interval = 600.0;
  /// Also a checkpoint every this many force samples [-]; 0: none (deterministic; tests).
  int checkpoint_samples = 0;
};

struct CutConfig {
  std::string source;
  RockConfig rock;
  BlockConfig block;
  ToolConfig tool;
  MotionConfig motion;
  SleepConfig sleep;
  CutOutputConfig output;
  double skin = 0.3;  ///< Verlet skin in smallest radii [-]
};

/// Reads and validates; throws io::InputError naming the file, key and allowed range.
CutConfig read_cut_config(const io::ConfigNode& root);

/// The block as a box specimen (what build_specimen generates for the scene).
calibrate::SpecimenConfig block_specimen_config(const CutConfig& c);

}  // namespace rockdem::cutting
