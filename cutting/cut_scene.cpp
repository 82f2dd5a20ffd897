#include "cutting/cut_scene.hpp"

#include <cmath>
#include <numbers>

#include "cutting/block_boundary.hpp"
#include "io/stl_file.hpp"
#include "kernel/tool_shapes.hpp"

namespace rockdem::cutting {
namespace {

using kernel::Vec3;

Eigen::Matrix3d rotation(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// The tool's mesh in its cutting pose with the tip at the origin: a pick's axis raised
// attack_angle above the backward direction and skewed by the tilt; a disc upright on its
// axle (+y) with its centre at the origin; an STL mesh as given, tip at its lowest point.
kernel::TriangleMesh posed_mesh(const CutConfig& c) {
  switch (c.tool.kind) {
    case ToolKind::kPick: {
      kernel::TriangleMesh m = kernel::make_pick(c.tool.pick);
      const double raise = 0.5 * std::numbers::pi - c.motion.attack_angle;
      m.transform(rotation(Vec3::UnitZ(), c.motion.tilt_angle) * rotation(Vec3::UnitY(), -raise),
                  Vec3::Zero());
      return m;
    }
    case ToolKind::kDisc:
      return kernel::make_disc(c.tool.disc);
    case ToolKind::kStl: {
      kernel::TriangleMesh m = c.tool.stl_mesh;
      Vec3 tip = m.vertices[0];
      for (const auto& v : m.vertices)
        if (v.z() < tip.z()) tip = v;
      m.transform(Eigen::Matrix3d::Identity(), -tip);
      return m;
    }
  }
  return {};
}

double front_extent(const kernel::TriangleMesh& m, double below) {
  double x = -1e300;  // the farthest-forward point of the part below the given height
  for (const auto& v : m.vertices)
    if (v.z() <= below) x = std::max(x, v.x());
  return x;
}

}  // namespace

Vec3 drum_tip(const kernel::Tool& tool) {
  // The vertex on the largest circle about the drum axis: the one that cuts deepest, wherever
  // the drum has turned (the lowest vertex is that only at the bottom of the arc).
  Vec3 tip = tool.vertices[0];
  double farthest = -1.0;
  for (const auto& v : tool.vertices) {
    const Vec3 arm = v - tool.pivot;
    const double radial = (arm - arm.dot(tool.axis) * tool.axis).squaredNorm();
    if (radial > farthest) farthest = radial, tip = v;
  }
  return tip;
}

CutScene make_cut_scene(const CutConfig& c) {
  CutScene scene;
  scene.block = calibrate::build_specimen(block_specimen_config(c), c.source);
  scene.mean_radius = scene.block.mean_radius;
  scene.solid_fraction = 1.0 - scene.block.report.porosity;
  const auto& packing = scene.block.packing;

  kernel::Particles particles;
  particles.reserve(packing.size());
  scene.held_layer = c.block.fixed_layer * 2.0 * scene.mean_radius;
  const double layer = scene.held_layer;
  scene.bottom_layer = c.block.bottom_thickness(layer);
  scene.boundary_layers = boundary_layers(packing, c.block, layer, scene.bottom_layer);
  const bool held = c.block.boundary == BlockBoundary::kHeld;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    particles.add(packing.position[i], packing.radius[i], c.rock.material.density);
    particles.fixed.back() = held && scene.boundary_layers[i];
    scene.fixed += particles.fixed.back();
  }
  kernel::SimulationOptions o;
  const auto& m = c.rock.material;
  o.bond = {m.k_n, m.k_T, m.R_n, m.R_T, 0.0, m.bond_shear_friction};
  o.friction = m.friction;
  o.rolling_friction = m.rolling_friction;
  o.flat_joint.elements = m.flat_joint_elements;
  o.flat_joint.radius_factor = m.flat_joint_radius;
  o.local_damping = c.rock.local_damping;
  o.time_step_safety = c.rock.time_step_safety;
  o.estimate = c.rock.time_step_estimate;
  o.spectral_interval = c.rock.spectral_interval;
  double r_min = packing.radius[0];
  for (double r : packing.radius) r_min = std::min(r_min, r);
  o.skin = c.skin * r_min;
  const Vec3 size(c.block.length, c.block.width, c.block.height);
  o.domain = Eigen::AlignedBox3d(Vec3(-size.x(), -size.y(), -0.5 * size.z()),
                                 Vec3(size.x(), size.y(), 3.0 * size.z()));
  o.freeze_escaped = true;  // chips thrown far off the block are frozen and counted
  o.max_escaped_fraction = 0.2;
  scene.simulation = std::make_unique<kernel::Simulation>(std::move(particles), o);
  scene.simulation->bond_neighbours(c.rock.bond_gap);
  if (!held)
    anchor_boundary_layers(*scene.simulation, scene.boundary_layers, c, scene.solid_fraction,
                           layer);
  if (c.rock.slit_fraction > 0.0)
    scene.slit_pairs = scene.simulation->slit_bonds(c.rock.slit_fraction, c.block.seed);

  kernel::Tool tool;
  tool.mesh = posed_mesh(c);
  tool.stiffness = c.tool.stiffness;
  tool.shear_stiffness = c.tool.stiffness * m.k_T / m.k_n;
  tool.friction = c.tool.friction;
  tool.overlap_limit = c.tool.overlap_limit;
  scene.tool_start = tool;
  scene.tool = scene.simulation->add_tool(tool);
  start_pass(c, scene, 0);
  return scene;
}

void start_pass(const CutConfig& c, CutScene& scene, int pass) {
  kernel::Tool t = scene.simulation->tool(scene.tool);  // the new start, placed below
  const double H = c.block.height, L = c.block.length, d = c.motion.depth;
  const double y = c.motion.tracks[pass];
  const double margin = 2.0 * scene.mean_radius * c.rock.radius_ratio;
  const double far_limit = 0.5 * L - scene.held_layer - 2.0 * d;
  kernel::TriangleMesh mesh = scene.tool_start.mesh;
  t.angular_speed = 0.0;
  t.free_rolling = false;
  switch (c.motion.kind) {
    case MotionKind::kLinear: {
      // Tip at depth d, the part of the tool below the surface just short of the block's face.
      const double x0 = -0.5 * L - margin - std::max(0.0, front_extent(mesh, d));
      mesh.transform(Eigen::Matrix3d::Identity(), Vec3(x0, y, H - d));
      t.pivot_start = Vec3(x0, y, H - d);
      t.velocity = Vec3(c.motion.speed, 0, 0);
      scene.travel = std::min(c.motion.travel, far_limit - x0);
      break;
    }
    case MotionKind::kDrum: {
      // Drum axis along y above the block; the tip circle dips d below the surface at x = 0.
      const double R = c.motion.drum_radius;
      const Vec3 centre(0.0, y, H - d + R);
      const double chord = std::sqrt(R * R - (R - d) * (R - d));  // half the groove's length
      const double entry = std::min(chord, 0.5 * L) + margin;
      const double exit = std::min(chord, far_limit);
      const double start_angle = std::asin(std::min(1.0, entry / R));
      const Vec3 axis = -Vec3::UnitY();  // the tip moves +x at the bottom
      mesh.transform(Eigen::Matrix3d::Identity(), Vec3(0.0, y, H - d));  // bottom pose
      mesh.transform(rotation(axis, -start_angle), centre - rotation(axis, -start_angle) * centre);
      t.pivot_start = centre;
      t.axis = axis;
      t.velocity = Vec3(c.motion.traverse, 0, 0);  // the drum advances along the cut
      t.angular_speed = c.motion.speed / R;
      scene.travel = std::min(c.motion.travel, R * (start_angle + std::asin(exit / R)));
      break;
    }
    case MotionKind::kRolling: {
      const double R = 0.5 * c.tool.disc.diameter;
      const double lead = std::sqrt(R * R - (R - d) * (R - d));  // contact arc's front
      const double x0 = -0.5 * L - margin - lead;
      mesh.transform(Eigen::Matrix3d::Identity(), Vec3(x0, y, H - d + R));
      t.pivot_start = Vec3(x0, y, H - d + R);
      t.axis = Vec3::UnitY();
      t.velocity = Vec3(c.motion.speed, 0, 0);
      t.angular_speed = c.motion.speed / R;  // rolling without slip: bottom point at rest
      t.free_rolling = c.motion.free_rolling;
      if (t.free_rolling) {
        const double m = std::abs(mesh.volume()) * 7850.0;  // steel
        t.rolling_inertia = 0.5 * m * R * R;
        t.bearing_moment = c.motion.bearing_moment;
      }
      scene.travel = std::min(c.motion.travel, far_limit - lead - x0);
      break;
    }
  }
  t.mesh = mesh;
  scene.simulation->place_tool(scene.tool, t);
  scene.duration = scene.travel / c.motion.speed;
}

ForceFrame force_frame(const CutConfig& c, const kernel::Tool& tool) {
  ForceFrame f;
  if (c.motion.kind == MotionKind::kDrum) {
    const Vec3 tip = drum_tip(tool);
    f.cutting = tool.velocity_at(tip).normalized();
    // The rock pushes the pick towards the drum axis: the normal is radial, square to it.
    const Vec3 inward = tool.pivot - tip;
    f.normal = (inward - inward.dot(tool.axis) * tool.axis).normalized();
    f.side = f.cutting.cross(f.normal);
  } else {
    f.cutting = Vec3::UnitX();
    f.normal = Vec3::UnitZ();
    f.side = Vec3::UnitY();  // x cross z is -y: the side force is reported along +y
  }
  return f;
}

}  // namespace rockdem::cutting
