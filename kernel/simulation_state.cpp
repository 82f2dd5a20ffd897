// What a checkpoint holds: every member of the simulation that changes while it runs. Members
// fixed at construction (radii, masses, bond rest lengths, options) come from rebuilding the
// scene and are only checked; derived scratch (force gathers) is rebuilt on the next step.
#include <algorithm>
#include <string>

#include "kernel/simulation.hpp"

namespace rockdem::kernel {
namespace {

// A loaded array must keep the length the rebuilt scene gave it.
template <class T>
void same_length(StateVisitor& v, const char* name, std::vector<T>& a) {
  const std::size_t expected = a.size();
  v.array(name, a);
  if (v.loading() && a.size() != expected)
    throw StateMismatch("'" + std::string(name) + "' holds " + std::to_string(a.size()) +
                        " entries where this scene has " + std::to_string(expected));
}

void visit_pairs(StateVisitor& v, PairArrays& p) {
  v.array("i", p.i);
  v.array("j", p.j);
  v.array("shear", p.shear);
  v.array("force", p.force);
  v.array("torque_i", p.torque_i);
  v.array("torque_j", p.torque_j);
  v.array("work", p.work);
  v.array("reach", p.reach);
  v.array("rolling", p.rolling);
  const std::size_t n = p.i.size();
  for (std::size_t m : {p.j.size(), p.shear.size(), p.force.size(), p.torque_i.size(),
                        p.torque_j.size(), p.work.size(), p.reach.size()})
    if (m != n) throw StateMismatch("pair arrays of different lengths");
  if (!p.rolling.empty() && p.rolling.size() != n)
    throw StateMismatch("pair arrays of different lengths");
}

void visit_particles(StateVisitor& v, Particles& p) {
  same_length(v, "position", p.position);
  same_length(v, "velocity", p.velocity);
  same_length(v, "angular_velocity", p.angular_velocity);
  same_length(v, "force", p.force);
  same_length(v, "torque", p.torque);
  same_length(v, "total_rotation", p.total_rotation);
  same_length(v, "orientation", p.orientation);
  same_length(v, "fixed", p.fixed);
  std::vector<double> radius = p.radius;  // fixed: checked, never overwritten
  same_length(v, "radius", radius);
  if (radius != p.radius) throw StateMismatch("the sphere radii differ from this scene's");
}

void visit_wall(StateVisitor& v, Wall& w) {
  v.value("point", w.point);
  v.value("velocity", w.velocity);
  v.value("reaction", w.reaction);
  v.value("displacement", w.displacement);
  v.value("moved_since_rebuild", w.moved_since_rebuild);
  v.array("candidates", w.candidates);
  v.array("shear", w.shear);
}

void visit_tool(StateVisitor& v, Tool& t) {
  v.value("pivot_start", t.pivot_start);
  v.value("pivot", t.pivot);
  v.value("axis", t.axis);
  v.value("angle", t.angle);
  v.value("velocity", t.velocity);
  v.value("angular_speed", t.angular_speed);
  v.value("reaction", t.reaction);
  v.value("moment", t.moment);
  v.value("work", t.work);
  v.value("touching", t.touching);
  v.value("deepest_overlap", t.deepest_overlap);
  v.value("reach", t.reach);
  v.array("mesh_vertices", t.mesh.vertices);
  same_length(v, "vertices", t.vertices);
  v.array("candidates", t.candidates);
  v.array("facet_start", t.facet_start);
  v.array("facet_list", t.facet_list);
  v.array("shear", t.shear);
  v.array("vertices_at_rebuild", t.vertices_at_rebuild);
  v.array("vertex_allowance", t.vertex_allowance);
  if (t.mesh.vertices.size() != t.vertices.size())
    throw StateMismatch("the tool mesh differs from this scene's");
}

// The compressed rows of facets near each candidate sphere index only real facets.
bool tool_rows_consistent(const Tool& t) {
  if (t.shear.size() != t.candidates.size()) return false;
  if (t.facet_start.empty()) return t.candidates.empty() && t.facet_list.empty();
  if (t.facet_start.size() != t.candidates.size() + 1 || t.facet_start.front() != 0 ||
      t.facet_start.back() != static_cast<int>(t.facet_list.size()))
    return false;
  for (std::size_t k = 1; k < t.facet_start.size(); ++k)
    if (t.facet_start[k] < t.facet_start[k - 1]) return false;
  const int facets = static_cast<int>(t.mesh.facet_count());
  for (int f : t.facet_list)
    if (f < 0 || f >= facets) return false;
  return true;
}

void visit_breaks(StateVisitor& v, std::vector<BondBreak>& breaks) {
  std::vector<double> time;
  std::vector<Vec3> position;
  std::vector<int> i, j, type;
  for (const auto& b : breaks) {
    time.push_back(b.time);
    position.push_back(b.position);
    i.push_back(b.i);
    j.push_back(b.j);
    type.push_back(static_cast<int>(b.type));
  }
  v.array("time", time);
  v.array("position", position);
  v.array("i", i);
  v.array("j", j);
  v.array("type", type);
  if (!v.loading()) return;
  const std::size_t n = time.size();
  if (position.size() != n || i.size() != n || j.size() != n || type.size() != n)
    throw StateMismatch("broken-bond arrays of different lengths");
  breaks.clear();
  for (std::size_t k = 0; k < n; ++k)
    breaks.push_back({time[k], position[k], static_cast<BondFailure>(type[k]), i[k], j[k]});
}

}  // namespace

void Simulation::visit_flat_joints(StateVisitor& v) {
  // Flattened, per bond: the frame's axis; the rotation's two components and then each
  // element slot's two shear components; each slot's break flag.
  constexpr std::size_t m = kMaxFlatJointElements, per_bond = 2 + 2 * m;
  const std::size_t n = flat_joint_.size();
  std::vector<Vec3> axis(n);
  std::vector<double> values(per_bond * n);
  std::vector<unsigned char> broken(m * n);
  for (std::size_t b = 0; b < n; ++b) {
    const FlatJointState& joint = flat_joint_[b];
    axis[b] = joint.axis;
    std::copy(joint.bend.begin(), joint.bend.end(), values.begin() + per_bond * b);
    std::copy(joint.shear.begin(), joint.shear.end(), values.begin() + per_bond * b + 2);
    std::copy(joint.broken.begin(), joint.broken.end(), broken.begin() + m * b);
  }
  same_length(v, "flat_joint_axis", axis);
  same_length(v, "flat_joint_values", values);
  same_length(v, "flat_joint_broken", broken);
  if (!v.loading()) return;
  for (std::size_t b = 0; b < n; ++b) {
    FlatJointState& joint = flat_joint_[b];
    joint.axis = axis[b];
    const auto first = values.begin() + per_bond * b;
    std::copy(first, first + 2, joint.bend.begin());
    std::copy(first + 2, first + per_bond, joint.shear.begin());
    std::copy(broken.begin() + m * b, broken.begin() + m * (b + 1), joint.broken.begin());
  }
}

void Simulation::visit_state(StateVisitor& v) {
  v.group("particles", [&] { visit_particles(v, particles_); });
  v.group("bonds", [&] {
    const std::vector<int> i = bonds_.i, j = bonds_.j;
    visit_pairs(v, bonds_);
    if (bonds_.i != i || bonds_.j != j) throw StateMismatch("the bonds differ from this scene's");
    same_length(v, "intact", bond_intact_);
    same_length(v, "separated", bond_separated_);
    v.array("failure", bond_failure_);  // per-step scratch, sized at the first step
    v.value("intact_count", intact_bonds_);
    if (flat_joints()) visit_flat_joints(v);
  });
  v.group("contacts", [&] { visit_pairs(v, contacts_); });
  long walls = static_cast<long>(walls_.size()), tools = static_cast<long>(tools_.size());
  v.value("wall_count", walls);
  v.value("tool_count", tools);
  if (walls != static_cast<long>(walls_.size()) || tools != static_cast<long>(tools_.size()))
    throw StateMismatch("the walls or tools differ from this scene's");
  for (std::size_t k = 0; k < walls_.size(); ++k)
    v.group("wall_" + std::to_string(k), [&] { visit_wall(v, walls_[k]); });
  for (std::size_t k = 0; k < tools_.size(); ++k)
    v.group("tool_" + std::to_string(k), [&] { visit_tool(v, tools_[k]); });
  v.group("breaks", [&] { visit_breaks(v, breaks_); });
  v.array("asleep", asleep_);
  v.array("removed", removed_);
  v.array("position_at_rebuild", position_at_rebuild_);
  v.array("damping_work", damping_work_);
  v.value("needs_rebuild", needs_rebuild_);
  v.value("max_displacement", max_displacement_);
  v.value("dt", dt_);
  v.value("dt_critical", dt_critical_);
  v.value("spectral_ratio", spectral_ratio_);
  v.value("builds_since_spectral", builds_since_spectral_);
  v.value("time", time_);
  v.value("steps", steps_);
  v.value("rebuilds", rebuilds_);
  v.value("escaped", escaped_);
  v.value("boundary_work", boundary_work_);
  v.value("friction_work", friction_work_);
  v.value("broken_energy", broken_energy_);
  v.value("asleep_energy", asleep_energy_);
  v.value("escaped_energy", escaped_energy_);
  v.value("swept_energy", swept_energy_);
  v.value("initial_energy", initial_energy_);
  if (!v.loading()) return;
  const auto n = particles_.size();
  auto in_range = [n](const std::vector<int>& a) {
    for (int x : a)
      if (x < 0 || static_cast<std::size_t>(x) >= n) return false;
    return true;
  };
  if (!in_range(contacts_.i) || !in_range(contacts_.j))
    throw StateMismatch("a contact names a sphere that does not exist");
  for (auto& t : tools_)
    if (!in_range(t.candidates) || !tool_rows_consistent(t))
      throw StateMismatch("the tool's contact candidates are inconsistent");
  for (auto& w : walls_)
    if (!in_range(w.candidates) || w.shear.size() != w.candidates.size())
      throw StateMismatch("a wall's contact candidates are inconsistent");
  if (!asleep_.empty() && asleep_.size() != n) throw StateMismatch("sleep flags of wrong length");
  if (!(dt_ > 0.0)) throw StateMismatch("the stored time step is not positive");
  bond_gather_dirty_ = true;
  contact_gather_dirty_ = true;
  active_.stale = true;
}

}  // namespace rockdem::kernel
