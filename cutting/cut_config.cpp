#include "cutting/cut_config.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "calibrate/specimen.hpp"
#include "io/stl_file.hpp"

namespace rockdem::cutting {
namespace {

using io::ConfigNode;
using io::Range;
namespace dim = io::dim;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string resolve(const ConfigNode& root, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || std::filesystem::exists(p)) return path;
  return (std::filesystem::path(root.file()).parent_path() / p).string();  // relative to the case
}

RockConfig read_rock(const ConfigNode& root) {
  const ConfigNode r = root.section("rock");
  r.allow_keys({"params", "material", "calibrated_radius", "radius", "radius_ratio", "bond_gap",
                "slit_fraction", "sigma_c", "sigma_t", "E", "nu"});
  RockConfig c;
  if (r.has("params") == r.has("material"))
    r.fail("params", "give exactly one of rock.params (a calibrated PARAMS.yaml) or rock.material");
  if (r.has("params")) {
    c.params_file = resolve(root, r.path_text("params"));
    if (!std::filesystem::is_regular_file(c.params_file))
      r.fail("params", "parameter file '" + c.params_file + "' not found");
    const calibrate::CalibratedRock calibrated = calibrate::read_calibrated_rock(c.params_file);
    c.material = calibrated.material;
    c.calibrated_radius = calibrated.radius;
    c.radius_ratio = calibrated.radius_ratio;
    c.bond_gap = calibrated.bond_gap;
    c.slit_fraction = calibrated.slit_fraction;
    c.local_damping = calibrated.local_damping;
    c.time_step_safety = calibrated.time_step_safety;
    c.time_step_estimate = calibrated.time_step_estimate;
    // The cut also wants the measured strengths (for the analytical models) and the rock name.
    const ConfigNode params = ConfigNode::load_file(c.params_file);
    const ConfigNode achieved = params.section("achieved");
    if (achieved.has("sigma_c") && achieved.has("sigma_t")) {
      c.sigma_c = achieved.section("sigma_c").quantity("mean", dim::kPressure, Range::positive());
      c.sigma_t = achieved.section("sigma_t").quantity("mean", dim::kPressure, Range::positive());
    }
    if (achieved.has("E") && achieved.has("nu")) {
      c.youngs_modulus = achieved.section("E").quantity("mean", dim::kPressure, Range::positive());
      c.poisson_ratio = achieved.section("nu").number("mean", Range::open(0.0, 0.5));
    }
    const ConfigNode target = params.section("target");
    c.target_sigma_c = target.quantity("sigma_c", dim::kPressure, Range::non_negative(), 0.0);
    c.target_sigma_t = target.quantity("sigma_t", dim::kPressure, Range::non_negative(), 0.0);
    if (params.has("rock")) c.rock_name = params.text("rock", {});
  } else {
    c.material = calibrate::read_material(r.section("material"));
    // The mean radius the micro-parameters belong to (Huang's scaling needs it).
    c.calibrated_radius = r.quantity("calibrated_radius", dim::kLength, Range::positive());
  }
  c.sigma_c = r.quantity("sigma_c", dim::kPressure, Range::non_negative(), c.sigma_c);
  c.sigma_t = r.quantity("sigma_t", dim::kPressure, Range::non_negative(), c.sigma_t);
  if (r.has("E")) c.youngs_modulus = r.quantity("E", dim::kPressure, Range::positive());
  if (r.has("nu")) c.poisson_ratio = r.number("nu", Range::open(0.0, 0.5));
  c.radius = r.quantity("radius", dim::kLength, Range::positive(), c.calibrated_radius);
  c.radius_ratio = r.number("radius_ratio", Range::closed(1.0, 10.0), c.radius_ratio);
  c.bond_gap = r.number("bond_gap", Range::closed(0.0, 1.0), c.bond_gap);
  c.slit_fraction = r.number("slit_fraction", calibrate::slit_fraction_range(), c.slit_fraction);
  c.material = calibrate::rescale_material(c.material, c.calibrated_radius, c.radius);
  return c;
}

BlockConfig read_block(const ConfigNode& b, double radius) {
  b.allow_keys({"length", "width", "height", "seed", "fixed_layer", "hold_sides", "bottom_layer",
                "boundary", "solid_fraction"});
  BlockConfig c;
  c.length = b.quantity("length", dim::kLength, Range::positive());
  c.width = b.quantity("width", dim::kLength, Range::positive());
  c.height = b.quantity("height", dim::kLength, Range::positive());
  const double smallest = std::min({c.length, c.width, c.height});
  if (smallest < 10.0 * radius)
    b.fail(c.height == smallest  ? "height"
           : c.width == smallest ? "width"
                                 : "length",
           "must be at least 10 particle radii (" + std::to_string(10.0 * radius) + " m)");
  c.seed = static_cast<std::uint64_t>(b.integer("seed", 0, 1L << 40, 1));
  c.fixed_layer = b.number("fixed_layer", Range::closed(0.5, 10.0), 2.0);
  c.hold_sides = b.flag("hold_sides", true);
  if (b.has("bottom_layer"))
    c.bottom_layer = b.quantity("bottom_layer", dim::kLength, Range::positive());
  c.solid_fraction = b.number("solid_fraction", Range::closed(0.3, 0.66), 0.61);
  c.boundary = b.text("boundary", {"held", "absorbing"}, "held") == "held"
                   ? BlockBoundary::kHeld
                   : BlockBoundary::kAbsorbing;
  return c;
}

// Checked before anything is generated or written (the block is built in run_cut).
void check_block_memory(const ConfigNode& root, const CutConfig& c) {
  const double n = calibrate::estimate_particle_count(block_specimen_config(c));
  if (const std::string problem = calibrate::memory_problem(n); !problem.empty())
    root.section("rock").fail("radius", problem);
}

ToolConfig read_tool(const ConfigNode& root, const calibrate::MaterialConfig& m) {
  const ConfigNode t = root.section("tool");
  t.allow_keys({"type", "friction", "stiffness", "stiffness_ratio", "overlap_limit", "file",
                "scale", "cone_angle", "tip_radius", "insert_diameter", "insert_length",
                "shank_diameter", "shank_length", "diameter", "tip_width", "edge_radius",
                "flank_angle", "hub_width", "segments"});
  ToolConfig c;
  const std::string type = t.text("type", {"pick", "disc", "stl"});
  c.kind = type == "pick" ? ToolKind::kPick : type == "disc" ? ToolKind::kDisc : ToolKind::kStl;
  c.friction = t.number("friction", Range::closed(0.0, 10.0), 0.3);
  // A ratio follows the rock when its file or radius changes; a stiffness in N/m does not.
  // Where one comes from the case file and the other from --set, the command line wins.
  const bool both = t.has("stiffness") && t.has("stiffness_ratio");
  if (both && t.overridden("stiffness") == t.overridden("stiffness_ratio"))
    t.fail("stiffness_ratio", "give tool.stiffness [N/m] or tool.stiffness_ratio [-], not both");
  const bool absolute = both ? t.overridden("stiffness") : t.has("stiffness");
  c.stiffness = absolute ? t.quantity("stiffness", dim::kStiffness, Range::positive())
                         : m.k_n * t.number("stiffness_ratio",
                                            Range{0.0, kMaxToolStiffnessRatio, true, false}, 1.0);
  c.overlap_limit = t.number("overlap_limit", Range{0.0, 1.0, true, false}, c.overlap_limit);
  auto& p = c.pick;
  auto& d = c.disc;
  switch (c.kind) {
    case ToolKind::kPick:
      p.cone_angle = t.number("cone_angle", Range::open(10 * kDeg, 170 * kDeg), p.cone_angle);
      p.tip_radius = t.quantity("tip_radius", dim::kLength, Range::non_negative(), p.tip_radius);
      p.insert_diameter =
          t.quantity("insert_diameter", dim::kLength, Range::positive(), p.insert_diameter);
      p.insert_length =
          t.quantity("insert_length", dim::kLength, Range::non_negative(), p.insert_length);
      p.shank_diameter =
          t.quantity("shank_diameter", dim::kLength, Range::positive(), p.shank_diameter);
      p.shank_length = t.quantity("shank_length", dim::kLength, Range::positive(), p.shank_length);
      p.segments = static_cast<int>(t.integer("segments", 6, 720, p.segments));
      break;
    case ToolKind::kDisc:
      d.diameter = t.quantity("diameter", dim::kLength, Range::positive(), d.diameter);
      d.tip_width = t.quantity("tip_width", dim::kLength, Range::positive(), d.tip_width);
      d.edge_radius = t.quantity("edge_radius", dim::kLength, Range::non_negative(), d.edge_radius);
      d.flank_angle = t.number("flank_angle", Range::open(1 * kDeg, 80 * kDeg), d.flank_angle);
      d.hub_width = t.quantity("hub_width", dim::kLength, Range::positive(), d.hub_width);
      d.segments = static_cast<int>(t.integer("segments", 12, 4000, d.segments));
      break;
    case ToolKind::kStl:
      c.stl_file = resolve(root, t.path_text("file"));
      if (!std::filesystem::is_regular_file(c.stl_file))
        t.fail("file", "STL file '" + c.stl_file + "' not found");
      c.stl_scale = t.quantity("scale", dim::kNone, Range::positive(), 1e-3);
      c.stl_mesh = io::read_stl(c.stl_file, c.stl_scale);  // a bad mesh stops the run here
      break;
  }
  return c;
}

MotionConfig read_motion(const ConfigNode& root, ToolKind tool, const BlockConfig& block) {
  const ConfigNode m = root.section("motion");
  m.allow_keys({"type", "speed", "depth", "attack_angle", "tilt_angle", "drum_radius", "traverse",
                "rolling", "bearing_moment", "travel", "spacing", "passes", "steady_from",
                "steady_to"});
  MotionConfig c;
  const std::string type =
      m.text("type", {"linear", "drum", "rolling"}, tool == ToolKind::kDisc ? "rolling" : "linear");
  c.kind = type == "linear" ? MotionKind::kLinear
           : type == "drum" ? MotionKind::kDrum
                            : MotionKind::kRolling;
  if (c.kind == MotionKind::kRolling && tool != ToolKind::kDisc)
    m.fail("type", "rolling needs tool.type: disc");
  c.speed = m.quantity("speed", dim::kVelocity, Range::open(0.0, 100.0), 1.0);
  c.depth = m.quantity("depth", dim::kLength, Range::positive());
  if (c.depth >= 0.8 * block.height)
    m.fail("depth",
           "must be below 0.8 x block.height (" + std::to_string(0.8 * block.height) + " m)");
  c.attack_angle = m.number("attack_angle", Range::open(5 * kDeg, 90 * kDeg), c.attack_angle);
  c.tilt_angle = m.number("tilt_angle", Range::closed(-45 * kDeg, 45 * kDeg), 0.0);
  c.drum_radius = m.quantity("drum_radius", dim::kLength, Range::positive(), c.drum_radius);
  if (c.kind == MotionKind::kDrum && c.drum_radius <= 2.0 * c.depth)
    m.fail("drum_radius", "must exceed twice motion.depth");
  c.traverse = m.quantity("traverse", dim::kVelocity, Range::closed(0.0, 0.5 * c.speed), 0.0);
  c.free_rolling = m.text("rolling", {"tied", "free"}, "tied") == "free";
  c.bearing_moment = m.quantity("bearing_moment", dim::kEnergy, Range::non_negative(), 0.0);
  c.travel = m.quantity("travel", dim::kLength, Range::positive(), block.length);
  // Successive parallel passes, centred on the block; the last one's forces are the result
  // (cutting next to the previous groove, as a TBM cutterhead or a drum's pick lacing does).
  const long passes = m.integer("passes", 1, 20, 1);
  const double spacing =
      passes > 1 || m.has("spacing") ? m.quantity("spacing", dim::kLength, Range::positive()) : 0.0;
  c.spacing = spacing;
  c.tracks.clear();
  for (long k = 0; k < passes; ++k) c.tracks.push_back((k - 0.5 * (passes - 1)) * spacing);
  if (passes == 1) c.tracks = {0.0};
  if (0.5 * (passes - 1) * spacing > 0.35 * block.width)
    m.fail("spacing",
           "the passes span more than 0.7 x block.width; widen the block or reduce "
           "the spacing");
  c.steady_from = m.number("steady_from", Range::closed(0.0, 0.95), 0.3);
  c.steady_to = m.number("steady_to", Range::closed(0.05, 1.0), 0.9);
  if (c.steady_to <= c.steady_from) m.fail("steady_to", "must exceed motion.steady_from");
  return c;
}

// The held layers must stay clear of the tool and the rock it breaks: a groove needs free rock
// of about two depths of cut on each side and below it, or the tool grinds the held spheres.
void check_clearance(const ConfigNode& root, const CutConfig& c) {
  const double d = c.motion.depth;
  const double layer = c.block.fixed_layer * 2.0 * c.rock.radius;
  double half_width = 0.0;  // of the tool's cross-section at the surface
  if (c.tool.kind == ToolKind::kPick)
    half_width = d * std::tan(0.5 * c.tool.pick.cone_angle) / std::sin(c.motion.attack_angle);
  else if (c.tool.kind == ToolKind::kDisc)
    half_width = 0.5 * c.tool.disc.tip_width + d * std::tan(c.tool.disc.flank_angle);
  double track = 0.0;
  for (double y : c.motion.tracks) track = std::max(track, std::abs(y));
  const double needed_half = track + half_width + 2.0 * d + (c.block.hold_sides ? layer : 0.0);
  const ConfigNode block = root.section("block");
  if (0.5 * c.block.width < needed_half)
    block.fail("width", "must be at least " + std::to_string(2.0 * needed_half) +
                            " m: the tool (half-width " + std::to_string(half_width) +
                            " m at the surface) needs two depths of cut of free rock to each "
                            "side before the held layer (" +
                            std::to_string(layer) + " m)");
  const double bottom = c.block.bottom_thickness(layer);
  const double needed_height = 3.0 * d + bottom;
  if (c.block.height < needed_height)
    block.fail(c.block.bottom_layer > 0.0 ? "bottom_layer" : "height",
               "needs a block height of at least " + std::to_string(needed_height) +
                   " m: two depths of cut of free rock below the cut, then the held bottom "
                   "layer (" +
                   std::to_string(bottom) + " m)");
}

}  // namespace

calibrate::SpecimenConfig block_specimen_config(const CutConfig& c) {
  calibrate::SpecimenConfig s;
  s.container.shape = calibrate::Shape::kBox;
  s.container.width = c.block.length;
  s.container.thickness = c.block.width;
  s.container.height = c.block.height;
  s.radius = c.rock.radius;
  s.radius_ratio = c.rock.radius_ratio;
  s.seed = c.block.seed;
  s.bond_gap = c.rock.bond_gap;
  s.slit_fraction = c.rock.slit_fraction;
  s.solid_fraction = c.block.solid_fraction;
  return s;
}

CutConfig read_cut_config(const ConfigNode& root) {
  root.allow_keys({"rock", "block", "tool", "motion", "sleep", "output", "neighbor", "time_step"});
  for (const char* key : {"rock", "block", "tool", "motion"})
    if (!root.has(key)) root.fail(key, "is missing");
  CutConfig c;
  c.source = root.file();
  c.rock = read_rock(root);
  c.block = read_block(root.section("block"), c.rock.radius);
  if (c.block.boundary == BlockBoundary::kAbsorbing &&
      (c.rock.youngs_modulus <= 0.0 || c.rock.poisson_ratio <= 0.0))
    root.section("rock").fail(c.rock.youngs_modulus <= 0.0 ? "E" : "nu",
                              "block.boundary: absorbing needs the rock's Young's modulus and "
                              "Poisson's ratio: a PARAMS.yaml with achieved E and nu, or rock.E "
                              "(> 0) and rock.nu (in (0, 0.5))");
  c.tool = read_tool(root, c.rock.material);
  c.motion = read_motion(root, c.tool.kind, c.block);
  check_clearance(root, c);
  check_block_memory(root, c);
  const ConfigNode sleep = root.section("sleep");
  sleep.allow_keys({"enabled", "distance"});
  c.sleep.enabled = sleep.flag("enabled", true);
  c.sleep.distance =
      sleep.quantity("distance", dim::kLength, Range::positive(), 4.0 * c.motion.depth);
  const ConfigNode out = root.section("output");
  out.allow_keys({"samples", "snapshots", "plot", "checkpoint_interval", "checkpoint_samples"});
  c.output.samples = static_cast<int>(out.integer("samples", 10, 1000000, 1000));
  c.output.snapshots = static_cast<int>(out.integer("snapshots", 0, 1000, 6));
  c.output.plot = out.flag("plot", true);
  c.output.checkpoint_interval =
      out.quantity("checkpoint_interval", dim::kTime, Range::non_negative(), 600.0);
  c.output.checkpoint_samples = static_cast<int>(out.integer("checkpoint_samples", 0, 1000000, 0));
  const ConfigNode neighbor = root.section("neighbor");
  neighbor.allow_keys({"skin"});
  c.skin = neighbor.number("skin", Range{0.0, 2.0, true, false}, 0.3);
  const ConfigNode step = root.section("time_step");
  step.allow_keys({"estimate", "spectral_interval"});
  c.rock.time_step_estimate = calibrate::read_time_step_estimate(step, c.rock.time_step_estimate);
  c.rock.spectral_interval = static_cast<int>(step.integer("spectral_interval", 1, 1000, 1));
  return c;
}

}  // namespace rockdem::cutting
