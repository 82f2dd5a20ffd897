#include "kernel/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "kernel/law_bond_brittle_lanes.hpp"
#include "kernel/law_contact_pair_lanes.hpp"
#include "kernel/law_rolling_resistance.hpp"
#include "kernel/neighbor_list.hpp"
#include "kernel/pair_draw.hpp"
#include "kernel/sphere_mesh_contact.hpp"
#include "kernel/time_step.hpp"

namespace rockdem::kernel {
namespace {
// Distance between two axis-aligned boxes (0 if they overlap).
double facet_distance_to_box(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Vec3 gap = (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0);
  return gap.norm();
}
}  // namespace

void PairArrays::push(int a, int b, const Vec3& s, double contact_reach, const Vec3& moment) {
  i.push_back(a);
  j.push_back(b);
  shear.push_back(s);
  reach.push_back(contact_reach);
  rolling.push_back(moment);
}

void PairArrays::resize_outputs() {
  work.assign(size(), 0.0);
  force.assign(size(), Vec3::Zero());
  torque_i.assign(size(), Vec3::Zero());
  torque_j.assign(size(), Vec3::Zero());
}

Simulation::Simulation(Particles particles, const SimulationOptions& options)
    : particles_(std::move(particles)), options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
  options_.bond.viscous_ratio = options_.viscous_damping;
  contact_ = {options_.bond.k_n, options_.bond.k_T, options_.friction, options_.viscous_damping};
  rolling_ = {options_.bond.k_T, options_.rolling_friction};
  if (options_.skin <= 0.0) {
    double r_min = particles_.size() ? particles_.radius[0] : 1.0;
    for (double r : particles_.radius) r_min = std::min(r_min, r);
    options_.skin = 0.3 * r_min;
  }
  bonded_to_.resize(particles_.size());
  damping_work_.assign(particles_.size(), 0.0);
  use_avx_ = options_.avx_bonds && avx_bond_lanes_available();
  use_avx_contacts_ = avx_contact_lanes_available();
}

double Simulation::time_step() const { return dt_; }

void Simulation::add_bond(int i, int j) {
  if (i > j) std::swap(i, j);
  const auto& p = particles_;
  bonds_.push(i, j, Vec3::Zero());
  bond_rest_.push_back((p.position[j] - p.position[i]).norm());
  bond_reduced_mass_.push_back(p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]));
  bond_intact_.push_back(1);
  bond_separated_.push_back(0);
  if (flat_joints()) {
    FlatJointState joint;
    joint.axis = any_perpendicular((p.position[j] - p.position[i]).normalized());
    flat_joint_.push_back(joint);
    const double radius = options_.flat_joint.radius_factor * std::min(p.radius[i], p.radius[j]);
    flat_joint_rho_.push_back(flat_joint_centroid(radius, options_.flat_joint.elements));
    flat_joint_broken_now_.push_back(0);
    flat_joint_released_.push_back(0.0);
  }
  bonded_to_[i].push_back(static_cast<int>(bonds_.size()) - 1);
  bonded_to_[j].push_back(static_cast<int>(bonds_.size()) - 1);
  ++intact_bonds_;
  bond_gather_dirty_ = true;
  needs_rebuild_ = true;
}

void Simulation::release_bond(std::size_t b, const Vec3& shear) {
  bond_intact_[b] = 0;
  --intact_bonds_;
  // The pair now interacts by frictional contact from the bond's rest length; it must be on
  // the contact list at once.
  contacts_.push(bonds_.i[b], bonds_.j[b], shear, bond_rest_[b]);
  contact_gather_dirty_ = true;
  bond_gather_dirty_ = true;  // the bond gather lists intact bonds only
}

int Simulation::slit_bonds(double fraction, std::uint64_t seed) {
  if (!(fraction >= 0.0 && fraction <= 1.0))
    throw std::invalid_argument("slit_bonds: the fraction must be in [0, 1]");
  if (flat_joints()) {  // slit interfaces: every element unbonded, the interface kept
    int slit = 0;
    for (std::size_t b = 0; b < bonds_.size(); ++b)
      if (bond_intact_[b] && pair_uniform(seed, bonds_.i[b], bonds_.j[b]) < fraction) {
        flat_joint_[b].broken.fill(1);
        ++slit;
      }
    return slit;
  }
  return release_bonds([&](int i, int j) { return pair_uniform(seed, i, j) < fraction; });
}

int Simulation::release_bonds(const std::function<bool(int, int)>& selected) {
  int released = 0;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    if (!bond_intact_[b] || !selected(bonds_.i[b], bonds_.j[b])) continue;
    release_bond(b);
    ++released;
  }
  contacts_.resize_outputs();
  needs_rebuild_ = true;
  return released;
}

int Simulation::bond_neighbours(double gap_ratio) {
  const auto& p = particles_;
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  int created = 0;
  for (auto [i, j] :
       close_pairs(p.position, p.radius, gap_ratio * r_max, options_.parallel_threshold)) {
    const double gap = (p.position[j] - p.position[i]).norm() - p.radius[i] - p.radius[j];
    if (gap <= gap_ratio * 0.5 * (p.radius[i] + p.radius[j])) {
      add_bond(i, j);
      ++created;
    }
  }
  return created;
}

int Simulation::add_wall(const Wall& wall) {
  walls_.push_back(wall);
  walls_.back().normal.normalize();
  needs_rebuild_ = true;
  return static_cast<int>(walls_.size()) - 1;
}

int Simulation::add_tool(const Tool& tool) {
  if (const std::string problem = tool.mesh.closedness_problem(); !problem.empty())
    throw std::invalid_argument("tool mesh: " + problem);
  if (!(tool.stiffness > 0.0) || !(tool.shear_stiffness >= 0.0) || !(tool.friction >= 0.0))
    throw std::invalid_argument(
        "tool: stiffness must be > 0 and shear stiffness and friction >= 0");
  if (tool.free_rolling && !(tool.rolling_inertia > 0.0))
    throw std::invalid_argument("tool: free rolling needs a rolling inertia > 0");
  if (!(tool.overlap_limit > 0.0 && tool.overlap_limit <= 1.0))
    throw std::invalid_argument("tool: overlap_limit must be in (0, 1]");
  tools_.push_back(tool);
  Tool& t = tools_.back();
  t.axis.normalize();
  t.place_vertices();
  t.measure_reach();
  needs_rebuild_ = true;
  return static_cast<int>(tools_.size()) - 1;
}

void Simulation::place_tool(int k, const Tool& start) {
  if (const std::string problem = start.mesh.closedness_problem(); !problem.empty())
    throw std::invalid_argument("tool mesh: " + problem);
  if (start.free_rolling && !(start.rolling_inertia > 0.0))
    throw std::invalid_argument("tool: free rolling needs a rolling inertia > 0");
  Tool& t = tools_.at(k);
  t.mesh = start.mesh;
  t.pivot_start = t.pivot = start.pivot_start;
  t.axis = start.axis.normalized();
  t.angle = 0.0;
  t.velocity = start.velocity;
  t.angular_speed = start.angular_speed;
  t.free_rolling = start.free_rolling;
  t.rolling_inertia = start.rolling_inertia;
  t.bearing_moment = start.bearing_moment;
  t.place_vertices();
  t.shear.assign(t.shear.size(), Vec3::Zero());
  t.measure_reach();
  needs_rebuild_ = true;
}

void Tool::place_vertices() {
  const Eigen::Matrix3d r = rotation();
  vertices.resize(mesh.vertices.size());
  for (std::size_t v = 0; v < vertices.size(); ++v)
    vertices[v] = pivot + r * (mesh.vertices[v] - pivot_start);
}

void Tool::measure_reach() {
  reach = 0.0;
  for (const Vec3& v : vertices) reach = std::max(reach, (v - pivot).norm());
}

void Simulation::set_awake(const std::vector<unsigned char>& awake) {
  auto& p = particles_;
  if (awake.size() != p.size()) throw std::invalid_argument("set_awake: one flag per sphere");
  asleep_.resize(p.size(), 0);
  std::vector<unsigned char> reachable(p.size(), 0);  // a tool may touch it before the next build
  for (const auto& t : tools_)
    for (int a : t.candidates) reachable[a] = 1;
  for (std::size_t a = 0; a < p.size(); ++a) {
    const unsigned char sleep = awake[a] || reachable[a] ? 0 : 1;
    if (sleep && !asleep_[a]) {
      if (initial_energy_ >= 0.0)  // before the first step it never entered the budget
        asleep_energy_ += p.kinetic_energy(a);
      p.velocity[a].setZero();
      p.angular_velocity[a].setZero();
    }
    if (asleep_[a] != sleep) active_.stale = true;  // the same flags again: the lists hold
    asleep_[a] = sleep;
  }
}

void Simulation::refresh_active() {
  const auto asleep = [&](int a) { return asleep_[a] != 0; };
  active_.particles.clear();
  for (int a = 0; a < static_cast<int>(particles_.size()); ++a)
    if (!asleep(a)) active_.particles.push_back(a);
  // A pair whose two ends sleep keeps its last force: neither end moves.
  active_.bonds.clear();
  for (int b = 0; b < static_cast<int>(bonds_.size()); ++b)
    if (bond_intact_[b] && !(asleep(bonds_.i[b]) && asleep(bonds_.j[b])))
      active_.bonds.push_back(b);
  active_.contacts.clear();
  for (int c = 0; c < static_cast<int>(contacts_.size()); ++c) {
    if (!(asleep(contacts_.i[c]) && asleep(contacts_.j[c])))
      active_.contacts.push_back(c);
    else
      contacts_.work[c] = 0.0;  // no sliding while asleep
  }
  active_.stale = false;
}

void Simulation::remove_from_play(const std::vector<int>& spheres) {
  auto& p = particles_;
  if (spheres.empty()) return;
  const double contacts_before = contact_energy();
  removed_.resize(p.size(), 0);
  for (int a : spheres) {
    if (a < 0 || a >= static_cast<int>(p.size()))
      throw std::invalid_argument("remove_from_play: no sphere " + std::to_string(a));
    swept_energy_ += p.kinetic_energy(a);
    p.velocity[a].setZero();
    p.angular_velocity[a].setZero();
    p.fixed[a] = 1;
    removed_[a] = 1;
  }
  rebuild();  // drops their contacts now, so that the energy they held can be booked
  swept_energy_ += contacts_before - contact_energy();
}

int Simulation::removed_count() const {
  return static_cast<int>(std::count(removed_.begin(), removed_.end(), 1));
}

int Simulation::asleep_count() const {
  return static_cast<int>(std::count(asleep_.begin(), asleep_.end(), 1));
}

double Simulation::coordination_number() const {
  int bonded = intact_bonds_;
  if (flat_joints()) {  // interfaces with a bonded element
    bonded = 0;
    for (std::size_t b = 0; b < bonds_.size(); ++b)
      bonded += bond_intact_[b] && flat_joint_[b].bonded(options_.flat_joint.elements) > 0;
  }
  return particles_.size() ? 2.0 * bonded / static_cast<double>(particles_.size()) : 0.0;
}

namespace {
// Adds to f and t what particle a receives from its pairs; entries are 2 k + side, side 1
// meaning a is the pair's j. Without a branch: the side is as good as random, and a
// mispredicted branch per entry cost more than the sums. f + (-1) F is f - F bit for bit.
inline void gather_pairs(const PairArrays& pairs, const std::vector<int>& start,
                         const std::vector<int>& entries, long a, Vec3& f, Vec3& t) {
  const Vec3* const torques[2] = {pairs.torque_i.data(), pairs.torque_j.data()};
  constexpr double kSign[2] = {1.0, -1.0};
  for (int e = start[a]; e < start[a + 1]; ++e) {
    const int k = entries[e] >> 1, side = entries[e] & 1;
    f += kSign[side] * pairs.force[k];
    t += torques[side][k];
  }
}
}  // namespace

void Simulation::build_gather(const PairArrays& pairs, std::vector<int>& start,
                              std::vector<int>& entries, const std::vector<unsigned char>* keep) {
  const std::size_t n = particles_.size();
  const auto kept = [&](std::size_t k) { return keep == nullptr || (*keep)[k] != 0; };
  start.assign(n + 1, 0);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!kept(k)) continue;
    ++start[pairs.i[k] + 1];
    ++start[pairs.j[k] + 1];
  }
  for (std::size_t a = 0; a < n; ++a) start[a + 1] += start[a];
  entries.resize(start[n]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!kept(k)) continue;
    entries[fill[pairs.i[k]]++] = static_cast<int>(2 * k);
    entries[fill[pairs.j[k]]++] = static_cast<int>(2 * k + 1);
  }
}

std::vector<std::pair<int, int>> Simulation::contact_candidates() const {
  const auto& p = particles_;
  const double skin = options_.skin;
  auto pairs = close_pairs(p.position, p.radius, skin, options_.parallel_threshold);
  // A broken bond made across a gap wider than the skin pushes back from its rest length,
  // beyond the radius sum the grid searches, until it separates: list it while it is within a
  // skin of that reach, or it would stop bearing compression at the next build.
  const std::size_t found = pairs.size();
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    if (bond_intact_[b] || bond_separated_[b]) continue;
    const int i = bonds_.i[b], j = bonds_.j[b];
    const double searched = p.radius[i] + p.radius[j] + skin;
    if (bond_rest_[b] <= searched) continue;
    const double reach = bond_rest_[b] + skin;
    const double d2 = (p.position[j] - p.position[i]).squaredNorm();
    if (d2 >= searched * searched && d2 < reach * reach) pairs.emplace_back(i, j);
  }
  if (pairs.size() != found) std::sort(pairs.begin(), pairs.end());
  return pairs;
}

void Simulation::rebuild() {
  const auto& p = particles_;
  const double skin = options_.skin;
  // Keep the shear history of pairs that stay on the list: merge the new sorted list with the
  // old one in (i, j) order (pairs of bonds broken since the last build sit unsorted at its end).
  std::vector<std::size_t> order(contacts_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto key = [&](std::size_t c) { return std::pair(contacts_.i[c], contacts_.j[c]); };
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return key(a) < key(b); });
  mark_separated_bonds();
  PairArrays next;
  std::size_t old = 0;
  const bool removals = !removed_.empty();
  for (auto [i, j] : contact_candidates()) {
    if (removals && (removed_[i] || removed_[j])) continue;
    bool bonded = false;
    double reach = p.radius[i] + p.radius[j];
    for (int b : bonded_to_[i]) {
      if (bonds_.i[b] != j && bonds_.j[b] != j) continue;
      if (bond_intact_[b]) bonded = true;
      if (!bond_separated_[b]) reach = bond_rest_[b];
    }
    if (bonded) continue;
    while (old < order.size() && key(order[old]) < std::pair(i, j)) ++old;
    const bool kept = old < order.size() && key(order[old]) == std::pair(i, j);
    next.push(i, j, kept ? contacts_.shear[order[old]] : Vec3::Zero(), reach,
              kept ? contacts_.rolling[order[old]] : Vec3::Zero());
  }
  contacts_ = std::move(next);
  contacts_.resize_outputs();
  if (bonds_.force.size() != bonds_.size()) bonds_.resize_outputs();
  contact_gather_dirty_ = true;

  for (auto& w : walls_) {
    std::vector<int> candidates;
    std::vector<Vec3> shear;
    std::size_t k = 0;
    for (int a = 0; a < static_cast<int>(p.size()); ++a) {
      if (removals && removed_[a]) continue;
      if (w.distance(p.position[a]) - p.radius[a] >= skin) continue;
      while (k < w.candidates.size() && w.candidates[k] < a) ++k;
      const bool kept = k < w.candidates.size() && w.candidates[k] == a;
      candidates.push_back(a);
      shear.push_back(kept ? w.shear[k] : Vec3::Zero());
    }
    w.candidates = std::move(candidates);
    w.shear = std::move(shear);
    w.moved_since_rebuild.setZero();
  }
  for (auto& t : tools_) find_tool_candidates(t);
  position_at_rebuild_ = p.position;
  max_displacement_ = 0.0;
  needs_rebuild_ = false;
  active_.stale = true;
  ++rebuilds_;
  update_time_step();
}

void Simulation::find_tool_candidates(Tool& t) {
  const auto& p = particles_;
  const double skin = options_.skin;
  Eigen::AlignedBox3d spheres;
  double r_max = 0.0;
  const bool removals = !removed_.empty();
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (removals && removed_[a]) continue;
    spheres.extend(p.position[a]);
    r_max = std::max(r_max, p.radius[a]);
  }
  // Facets within reach of the spheres' bounding box are searched; the others only get an
  // allowance for how far they may move before the next build.
  std::vector<int> active;
  Eigen::AlignedBox3d active_box;
  std::vector<Eigen::AlignedBox3d> facet_box(t.mesh.facets.size());
  t.vertex_allowance.assign(t.vertices.size(), std::numeric_limits<double>::infinity());
  for (std::size_t f = 0; f < facet_box.size(); ++f) {
    for (int v : t.mesh.facets[f]) facet_box[f].extend(t.vertices[v]);
    const double gap = spheres.isEmpty() ? std::numeric_limits<double>::infinity()
                                         : facet_distance_to_box(facet_box[f], spheres) - r_max;
    const double allowance = std::max(gap, skin);
    for (int v : t.mesh.facets[f])
      t.vertex_allowance[v] = std::min(t.vertex_allowance[v], allowance);
    if (gap < skin) {
      active.push_back(static_cast<int>(f));
      active_box.extend(facet_box[f]);
    }
  }
  std::vector<int> candidates, start{0}, list;
  std::vector<Vec3> shear;
  std::size_t k = 0;
  for (int a = 0; a < static_cast<int>(p.size()) && !active.empty(); ++a) {
    if (removals && removed_[a]) continue;
    const double reach = p.radius[a] + skin;
    if (active_box.exteriorDistance(p.position[a]) >= reach) continue;
    const std::size_t before = list.size();
    for (int f : active) {
      if (facet_box[f].exteriorDistance(p.position[a]) >= reach) continue;
      const auto& tri = t.mesh.facets[f];
      const Vec3 q = closest_point_on_triangle(p.position[a], t.vertices[tri[0]],
                                               t.vertices[tri[1]], t.vertices[tri[2]])
                         .point;
      if ((q - p.position[a]).norm() < reach) list.push_back(f);
    }
    if (list.size() == before) continue;
    if (!asleep_.empty()) asleep_[a] = 0;  // a sphere a tool may touch is never asleep
    while (k < t.candidates.size() && t.candidates[k] < a) ++k;
    const bool kept = k < t.candidates.size() && t.candidates[k] == a;
    candidates.push_back(a);
    start.push_back(static_cast<int>(list.size()));
    shear.push_back(kept ? t.shear[k] : Vec3::Zero());
  }
  t.candidates = std::move(candidates);
  t.facet_start = std::move(start);
  t.facet_list = std::move(list);
  t.shear = std::move(shear);
  t.vertices_at_rebuild = t.vertices;
}

double Simulation::tool_travel_excess() const {
  // Largest (vertex travel since the build - its allowance); > -skin means it has moved.
  double excess = -std::numeric_limits<double>::infinity();
  for (const auto& t : tools_) {
    if (t.vertices_at_rebuild.size() != t.vertices.size())
      return std::numeric_limits<double>::infinity();  // moved or re-placed: build again
    for (std::size_t v = 0; v < t.vertices.size(); ++v)
      excess = std::max(excess,
                        (t.vertices[v] - t.vertices_at_rebuild[v]).norm() - t.vertex_allowance[v]);
  }
  return excess;
}

void Simulation::compute_bond_forces() {
  bond_failure_.assign(bonds_.size(), 0);
  const double dt = dt_;
  const bool listed = !asleep_.empty();
  const int* list = active_.bonds.data();
  const auto n = static_cast<long>(listed ? active_.bonds.size() : bonds_.size());
  if (flat_joints()) {  // one interface at a time: its elements are the inner loop
#pragma omp parallel for schedule(guided, 64) if (n > options_.parallel_threshold)
    for (long item = 0; item < n; ++item) {
      const long b = listed ? list[item] : item;
      if (bond_intact_[b]) compute_flat_joint(b, dt);
    }
    return;
  }
  // The intact bonds of each chunk are packed and go eight to an AVX group (or four and two in
  // SSE2 lanes; law_bond_brittle_lanes.hpp: bit for bit the scalar law, so the grouping cannot
  // change a result). Packing matters where many listed pairs are not bonds any more: a slit
  // rock lists its slit pairs here too (70-80 % of them), and a cut block its broken bonds.
  // Guided chunks in every particle and pair loop: each writes per-item outputs and reduces
  // only with max and min, so any split of the items gives the same bits. Static halves left
  // the faster thread waiting: on this VM one vCPU runs the kernel 12-33 % slower than the
  // other (docs/performance.md, "Load balance").
  constexpr long kChunk = 8 * kAvxBondLanes;
  static_assert(kAvxBondLanes % Double4::kLanes == 0);
  const long chunks = (n + kChunk - 1) / kChunk;
  const bool avx_bonds = use_avx_;
  const BondArraysView view = bond_arrays_view();
#pragma omp parallel for schedule(guided, 4) if (n > options_.parallel_threshold)
  for (long chunk = 0; chunk < chunks; ++chunk) {
    long intact[kChunk];
    int count = 0;
    for (long item = chunk * kChunk; item < std::min(n, (chunk + 1) * kChunk); ++item) {
      const long b = listed ? list[item] : item;
      intact[count] = b;  // kept only where the bond is intact: no branch to mispredict
      count += bond_intact_[b] != 0;
    }
    int done = 0;
    if (avx_bonds)
      for (; done + kAvxBondLanes <= count; done += kAvxBondLanes)
        compute_bond_group_avx(options_.bond, view, intact + done, dt);
    for (; done + Double4::kLanes <= count; done += Double4::kLanes)
      compute_bond_lanes<Double4>(intact + done, dt);
    if (count - done >= 2) {
      compute_bond_lanes<Double2>(intact + done, dt);
      done += 2;
    }
    for (int c = done; c < count; ++c) compute_bond(intact[c], dt);
  }
}

PairKinematics Simulation::pair_kinematics(int i, int j) const {
  const auto& p = particles_;
  return sphere_pair_kinematics(p.position[i], p.position[j], p.radius[i], p.radius[j],
                                p.velocity[i], p.velocity[j], p.angular_velocity[i],
                                p.angular_velocity[j]);
}

void Simulation::compute_bond(long b, double dt) {
  const auto k = pair_kinematics(bonds_.i[b], bonds_.j[b]);
  const auto r = bond_brittle_force(options_.bond, k, bond_rest_[b], bonds_.shear[b],
                                    bond_reduced_mass_[b], dt);
  bond_failure_[b] = static_cast<unsigned char>(r.failure);
  const Vec3 lever = k.normal.cross(r.force_on_i);
  bonds_.force[b] = r.force_on_i;
  bonds_.torque_i[b] = k.arm_i * lever;
  bonds_.torque_j[b] = k.arm_j * lever;
}

void Simulation::compute_flat_joint(long b, double dt) {
  const auto& p = particles_;
  const int i = bonds_.i[b], j = bonds_.j[b];
  const auto k = pair_kinematics(i, j);
  const auto r =
      flat_joint_force(options_.bond, options_.friction, options_.flat_joint.elements,
                       flat_joint_rho_[b], k, p.angular_velocity[i], p.angular_velocity[j],
                       bond_rest_[b], flat_joint_[b], bond_reduced_mass_[b], dt);
  bond_failure_[b] = static_cast<unsigned char>(r.broken_now ? r.last_failure : BondFailure::kNone);
  flat_joint_broken_now_[b] = static_cast<unsigned char>(r.broken_now);
  flat_joint_released_[b] = r.released;
  bonds_.work[b] = r.slip_work;
  const Vec3 lever = k.normal.cross(r.force_on_i);
  bonds_.force[b] = r.force_on_i;
  bonds_.torque_i[b] = k.arm_i * lever + r.moment_on_i;
  bonds_.torque_j[b] = k.arm_j * lever - r.moment_on_i;
}

void Simulation::break_flat_joints() {
  const auto& p = particles_;
  const int elements = options_.flat_joint.elements;
  const bool listed = !asleep_.empty();
  const std::size_t n = listed ? active_.bonds.size() : bonds_.size();
  for (std::size_t item = 0; item < n; ++item) {
    const std::size_t b = listed ? active_.bonds[item] : item;
    if (!bond_intact_[b]) continue;
    friction_work_ += bonds_.work[b];
    FlatJointState& joint = flat_joint_[b];
    if (!flat_joint_broken_now_[b] && joint.bonded(elements) > 0) continue;
    const int i = bonds_.i[b], j = bonds_.j[b];
    const Vec3 d = p.position[j] - p.position[i];
    if (flat_joint_broken_now_[b]) {
      broken_energy_ += flat_joint_released_[b];
      const Vec3 point = p.position[i] + d * p.radius[i] / (p.radius[i] + p.radius[j]);
      for (int e = 0; e < flat_joint_broken_now_[b]; ++e)
        breaks_.push_back({time_, point, static_cast<BondFailure>(bond_failure_[b]), i, j});
    }
    if (joint.bonded(elements) > 0) continue;
    // With every element broken the interface still bears compression and resists rolling
    // through its elements. Once every element is open and the surfaces are apart, the pair
    // has separated: it goes on as a contact that forms on touch (nothing acts at that moment).
    const double distance = d.norm(), touch = p.radius[i] + p.radius[j];
    if (distance < touch || distance < bond_rest_[b]) continue;
    const double u = distance - bond_rest_[b], rho = flat_joint_rho_[b];
    bool open = true;
    for (int e = 0; e < elements && open; ++e)
      open = flat_joint_opening(joint, u, rho, e, elements) >= 0.0;
    if (!open) continue;
    broken_energy_ += flat_joint_energy(options_.bond, elements, rho, u, joint);
    bonds_.force[b].setZero();
    bonds_.torque_i[b].setZero();
    bonds_.torque_j[b].setZero();
    bonds_.work[b] = 0.0;
    release_bond(b);
    contacts_.reach.back() = touch;
    bond_separated_[b] = 1;
    if (listed) active_.contacts.push_back(static_cast<int>(contacts_.size()) - 1);
  }
  if (contact_gather_dirty_) contacts_.resize_outputs();
}

namespace {
// The doubles of a Vec3 array (null for an empty one: data()->data() would call through null).
template <class V>
auto raw(V& v) {
  return v.empty() ? nullptr : v.data()->data();
}
}  // namespace

BondArraysView Simulation::bond_arrays_view() {
  auto& p = particles_;
  return {raw(p.position),     raw(p.velocity),           raw(p.angular_velocity),
          p.radius.data(),     bonds_.i.data(),           bonds_.j.data(),
          bond_rest_.data(),   bond_reduced_mass_.data(), raw(bonds_.shear),
          raw(bonds_.force),   raw(bonds_.torque_i),      raw(bonds_.torque_j),
          bond_failure_.data()};
}

template <class D>
void Simulation::compute_bond_lanes(const long* b, double dt) {
  constexpr int L = D::kLanes;
  const auto& p = particles_;
  const Vec3 *xi[L], *xj[L], *vi[L], *vj[L], *wi[L], *wj[L];
  double ri[L], rj[L], rest[L], mass[L];
  Vec3 *shear[L], *force[L], *torque_i[L], *torque_j[L];
  for (int l = 0; l < L; ++l) {
    const int i = bonds_.i[b[l]], j = bonds_.j[b[l]];
    xi[l] = &p.position[i], xj[l] = &p.position[j];
    vi[l] = &p.velocity[i], vj[l] = &p.velocity[j];
    wi[l] = &p.angular_velocity[i], wj[l] = &p.angular_velocity[j];
    ri[l] = p.radius[i], rj[l] = p.radius[j];
    rest[l] = bond_rest_[b[l]], mass[l] = bond_reduced_mass_[b[l]];
    shear[l] = &bonds_.shear[b[l]];
    force[l] = &bonds_.force[b[l]];
    torque_i[l] = &bonds_.torque_i[b[l]], torque_j[l] = &bonds_.torque_j[b[l]];
  }
  using V = LaneVec3<D>;
  const BondLanesInput<D> in{V::gather(xi),   V::gather(xj),  V::gather(vi), V::gather(vj),
                             V::gather(wi),   V::gather(wj),  D::gather(ri), D::gather(rj),
                             D::gather(rest), D::gather(mass)};
  V u = V::gather(shear);
  const auto r = bond_brittle_force_lanes(options_.bond, in, u, dt);
  u.scatter(shear);
  r.force_on_i.scatter(force);
  r.torque_i.scatter(torque_i);
  r.torque_j.scatter(torque_j);
  for (int l = 0; l < L; ++l) bond_failure_[b[l]] = static_cast<unsigned char>(r.failure[l]);
}

Vec3 Simulation::coulomb_capped_shear(const Vec3& shear, double overlap) const {
  const double limit = contact_.friction * contact_.k_n * overlap;
  const double trial = contact_.k_T * shear.norm();
  return trial > limit ? Vec3(shear * (limit / trial)) : shear;
}

void Simulation::mark_separated_bonds() {
  const auto& p = particles_;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const int i = contacts_.i[c], j = contacts_.j[c];
    if (contacts_.reach[c] != p.radius[i] + p.radius[j]) continue;
    for (int b : bonded_to_[i])
      if ((bonds_.i[b] == j || bonds_.j[b] == j) && !bond_intact_[b]) bond_separated_[b] = 1;
  }
}

void Simulation::break_bonds() {
  if (flat_joints()) return break_flat_joints();
  const auto& p = particles_;
  const bool listed = !asleep_.empty();
  const std::size_t n = listed ? active_.bonds.size() : bonds_.size();
  for (std::size_t item = 0; item < n; ++item) {
    const std::size_t b = listed ? active_.bonds[item] : item;
    if (!bond_failure_[b]) continue;
    const int i = bonds_.i[b], j = bonds_.j[b];
    const Vec3 point =
        p.position[i] + (p.position[j] - p.position[i]) * p.radius[i] / (p.radius[i] + p.radius[j]);
    breaks_.push_back({time_, point, static_cast<BondFailure>(bond_failure_[b]), i, j});
    // A compressed bond's normal spring carries on as its contact (same reach and stiffness),
    // and its shear spring at most up to the contact's Coulomb limit: a bond sheared off
    // under compression slides on at mu F_n, with no jump to zero. The rest of its energy is
    // released.
    const double u = (p.position[j] - p.position[i]).norm() - bond_rest_[b];
    const Vec3 kept_shear = u < 0.0 ? coulomb_capped_shear(bonds_.shear[b], -u) : Vec3::Zero();
    broken_energy_ += bond_brittle_energy(options_.bond, u, bonds_.shear[b]) -
                      (u < 0.0 ? 0.5 * contact_.k_n * u * u : 0.0) -
                      0.5 * contact_.k_T * kept_shear.squaredNorm();
    bonds_.force[b].setZero();
    bonds_.torque_i[b].setZero();
    bonds_.torque_j[b].setZero();
    release_bond(b, kept_shear);
    // A listed bond has an awake end, so its contact is active too.
    if (listed) active_.contacts.push_back(static_cast<int>(contacts_.size()) - 1);
  }
  if (contact_gather_dirty_) contacts_.resize_outputs();
}

void Simulation::compute_contact_forces() {
  const auto& p = particles_;
  const double dt = dt_;
  const bool listed = !asleep_.empty();
  const int* list = active_.contacts.data();
  const auto n = static_cast<long>(listed ? active_.contacts.size() : contacts_.size());
  // The contacts within reach of each chunk are packed and go eight to an AVX group (or four
  // and two in SSE2 lanes), bit for bit the scalar function (law_contact_pair_lanes.hpp), so
  // neither the grouping nor the thread split changes a result. Packing matters: unlike the
  // bonds, a good part of the listed pairs are apart at any step (over 40 % in a slit rock).
  constexpr long kChunk = 8 * kAvxContactLanes;
  static_assert(kAvxContactLanes % Double4::kLanes == 0);
  const long chunks = (n + kChunk - 1) / kChunk;
  const bool lanes = options_.contact_lanes, avx = lanes && use_avx_contacts_;
  const ContactArraysView view = contact_arrays_view();
#pragma omp parallel for schedule(guided, 4) if (n > options_.parallel_threshold)
  for (long chunk = 0; chunk < chunks; ++chunk) {
    long within[kChunk], apart[kChunk];
    int count = 0, gone = 0;
    for (long item = chunk * kChunk; item < std::min(n, (chunk + 1) * kChunk); ++item) {
      const long c = listed ? list[item] : item;
      const Vec3 d = p.position[contacts_.j[c]] - p.position[contacts_.i[c]];
      const double reach = contacts_.reach[c];
      // Sorted without a branch: about half the pairs of a slit rock are apart.
      const bool inside = d.squaredNorm() < reach * reach;
      within[count] = c, apart[gone] = c;
      count += inside, gone += !inside;
    }
    for (int k = 0; k < gone; ++k) {
      const long c = apart[k];
      // Apart from both its installed reach and the touch of the two surfaces, a broken bond
      // or a slit pair has separated: from now on it touches only when the surfaces do, as any
      // new contact (Yade's JCFpm deletes such an interaction). No force acts either way, so
      // nothing jumps. Per contact: the same for any split of the loop.
      const int ci = contacts_.i[c], cj = contacts_.j[c];
      const double touch = p.radius[ci] + p.radius[cj];
      if (contacts_.reach[c] != touch &&
          (p.position[cj] - p.position[ci]).squaredNorm() >= touch * touch)
        contacts_.reach[c] = touch;
      contacts_.work[c] = 0.0;
      contacts_.shear[c].setZero();
      contacts_.rolling[c].setZero();
      contacts_.force[c].setZero();
      contacts_.torque_i[c].setZero();
      contacts_.torque_j[c].setZero();
    }
    int done = 0;
    if (avx)
      for (; done + kAvxContactLanes <= count; done += kAvxContactLanes)
        compute_contact_group_avx(contact_, rolling_, view, within + done, dt);
    if (lanes) {
      for (; done + Double4::kLanes <= count; done += Double4::kLanes)
        compute_contact_lanes<Double4>(within + done, dt);
      if (count - done >= 2) {
        compute_contact_lanes<Double2>(within + done, dt);
        done += 2;
      }
    }
    for (int c = done; c < count; ++c) compute_contact(within[c], dt);
  }
  // Fixed order; the contacts left out have no work (0 added changes no bit).
  for (long item = 0; item < n; ++item)
    friction_work_ += contacts_.work[listed ? list[item] : item];
}

void Simulation::compute_contact(long c, double dt) {
  const auto& p = particles_;
  const int i = contacts_.i[c], j = contacts_.j[c];
  const ContactPairBodies b{
      p.position[i], p.position[j],         p.radius[i],           p.radius[j], p.velocity[i],
      p.velocity[j], p.angular_velocity[i], p.angular_velocity[j], p.mass[i],   p.mass[j]};
  const auto r = contact_pair_force(contact_, rolling_, b, contacts_.reach[c], contacts_.shear[c],
                                    contacts_.rolling[c], dt);
  contacts_.work[c] = r.work;
  contacts_.force[c] = r.force_on_i;
  contacts_.torque_i[c] = r.torque_i;
  contacts_.torque_j[c] = r.torque_j;
}

template <class D>
void Simulation::compute_contact_lanes(const long* c, double dt) {
  constexpr int L = D::kLanes;
  const auto& p = particles_;
  const Vec3 *xi[L], *xj[L], *vi[L], *vj[L], *wi[L], *wj[L];
  double ri[L], rj[L], mi[L], mj[L], reach[L], work[L];
  Vec3 *shear[L], *moment[L], *force[L], *torque_i[L], *torque_j[L];
  for (int l = 0; l < L; ++l) {
    const int i = contacts_.i[c[l]], j = contacts_.j[c[l]];
    xi[l] = &p.position[i], xj[l] = &p.position[j];
    vi[l] = &p.velocity[i], vj[l] = &p.velocity[j];
    wi[l] = &p.angular_velocity[i], wj[l] = &p.angular_velocity[j];
    ri[l] = p.radius[i], rj[l] = p.radius[j];
    mi[l] = p.mass[i], mj[l] = p.mass[j];
    reach[l] = contacts_.reach[c[l]];
    shear[l] = &contacts_.shear[c[l]];
    moment[l] = &contacts_.rolling[c[l]];
    force[l] = &contacts_.force[c[l]];
    torque_i[l] = &contacts_.torque_i[c[l]], torque_j[l] = &contacts_.torque_j[c[l]];
  }
  using V = LaneVec3<D>;
  const ContactLanesInput<D> in{V::gather(xi), V::gather(xj), V::gather(vi),   V::gather(vj),
                                V::gather(wi), V::gather(wj), D::gather(ri),   D::gather(rj),
                                D::gather(mi), D::gather(mj), D::gather(reach)};
  V u = V::gather(shear);
  V m = V::gather(moment);
  const auto r = contact_pair_force_lanes(contact_, rolling_, in, u, m, dt);
  u.scatter(shear);
  if (rolling_.coefficient > 0.0) m.scatter(moment);
  r.force_on_i.scatter(force);
  r.torque_i.scatter(torque_i);
  r.torque_j.scatter(torque_j);
  r.work.scatter(work);
  for (int l = 0; l < L; ++l) contacts_.work[c[l]] = work[l];
}

ContactArraysView Simulation::contact_arrays_view() {
  auto& p = particles_;
  return {raw(p.position),         raw(p.velocity),        raw(p.angular_velocity),
          p.radius.data(),         p.mass.data(),          contacts_.i.data(),
          contacts_.j.data(),      contacts_.reach.data(), raw(contacts_.shear),
          raw(contacts_.rolling),  raw(contacts_.force),   raw(contacts_.torque_i),
          raw(contacts_.torque_j), contacts_.work.data()};
}

void Simulation::gather_forces() {
  if (bond_gather_dirty_) {
    // Only the intact bonds: a released bond's force and torques are +0, and a sum that
    // starts at +0 is never -0, so leaving their +0 and -0 terms out changes no bit, while in
    // a slit rock they are 70-80 % of the bond entries.
    build_gather(bonds_, bond_gather_start_, bond_gather_, &bond_intact_);
    bond_gather_dirty_ = false;
  }
  if (contact_gather_dirty_) {
    build_gather(contacts_, contact_gather_start_, contact_gather_);
    contact_gather_dirty_ = false;
  }
  auto& p = particles_;
  const bool listed = !asleep_.empty();  // sleepers are not integrated: no force needed
  const int* list = active_.particles.data();
  const auto n = static_cast<long>(listed ? active_.particles.size() : p.size());
#pragma omp parallel for schedule(guided, 256) if (n > options_.parallel_threshold)
  for (long item = 0; item < n; ++item) {
    const long a = listed ? list[item] : item;
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    gather_pairs(bonds_, bond_gather_start_, bond_gather_, a, f, t);
    gather_pairs(contacts_, contact_gather_start_, contact_gather_, a, f, t);
    p.force[a] = f;
    p.torque[a] = t;
  }
}

void Simulation::compute_wall_forces() {
  auto& p = particles_;
  const double dt = dt_;
  for (auto& w : walls_) {
    const FrictionalParams law{w.stiffness, w.shear_stiffness, w.friction,
                               options_.viscous_damping};
    const auto n = static_cast<long>(w.candidates.size());
    auto& on_sphere = boundary_scratch_.on_sphere;
    auto& slip = boundary_scratch_.slip;
    on_sphere.assign(n, Vec3::Zero());
    slip.assign(n, 0.0);
#pragma omp parallel for schedule(static) if (n > options_.parallel_threshold)
    for (long c = 0; c < n; ++c) {
      const int a = w.candidates[c];
      const double s = w.distance(p.position[a]);
      PairKinematics k;
      k.normal = -w.normal;
      k.distance = s;
      k.arm_i = s;
      k.arm_j = 0.0;
      k.relative_velocity =
          w.velocity - p.velocity[a] - (s * p.angular_velocity[a]).cross(k.normal);
      k.twist_rate = 0.0;  // the wall's shear spring lives in the wall's frame
      const auto r = frictional_force(law, k, p.radius[a] - s, w.shear[c], p.mass[a], dt);
      on_sphere[c] = r.force_on_i;
      slip[c] = r.slip_work;
      p.force[a] += r.force_on_i;
      p.torque[a] += s * k.normal.cross(r.force_on_i);
    }
    Vec3 reaction = Vec3::Zero();
    int touching = 0;
    for (long c = 0; c < n; ++c) {  // fixed order: thread-count independent
      reaction -= on_sphere[c];
      friction_work_ += slip[c];
      touching += on_sphere[c] != Vec3::Zero();
    }
    w.reaction = reaction;
    w.touching = touching;
  }
}

void Simulation::compute_tool_forces() {
  auto& p = particles_;
  const double dt = dt_;
  for (auto& t : tools_) {
    const FrictionalParams law{t.stiffness, t.shear_stiffness, t.friction,
                               options_.viscous_damping};
    const auto n = static_cast<long>(t.candidates.size());
    auto& on_sphere = boundary_scratch_.on_sphere;
    auto& at = boundary_scratch_.at;
    auto& slip = boundary_scratch_.slip;
    auto& touching = boundary_scratch_.touching;
    auto& overlap = boundary_scratch_.overlap;
    on_sphere.assign(n, Vec3::Zero());
    at.assign(n, Vec3::Zero());
    slip.assign(n, 0.0);
    overlap.assign(n, 0.0);
    touching.assign(n, 0);
#pragma omp parallel for schedule(static) if (n > options_.parallel_threshold)
    for (long c = 0; c < n; ++c) {
      const int a = t.candidates[c];
      const auto g = t.candidate_contact(c, p.position[a], p.radius[a]);
      if (!g.touching) {
        t.shear[c].setZero();
        continue;
      }
      PairKinematics k;
      k.normal = g.normal;
      k.distance = g.distance;
      k.arm_i = g.distance;
      k.arm_j = 0.0;
      k.relative_velocity = t.velocity_at(g.point) - p.velocity[a] -
                            (g.distance * p.angular_velocity[a]).cross(k.normal);
      k.twist_rate = 0.0;  // the shear spring is carried in the world frame, as for walls
      const auto r = frictional_force(law, k, g.overlap, t.shear[c], p.mass[a], dt);
      on_sphere[c] = r.force_on_i;
      at[c] = g.point;
      slip[c] = r.slip_work;
      overlap[c] = g.overlap;
      touching[c] = 1;
      p.force[a] += r.force_on_i;
      p.torque[a] += g.distance * k.normal.cross(r.force_on_i);
    }
    Vec3 reaction = Vec3::Zero(), moment = Vec3::Zero();
    int count = 0;
    for (long c = 0; c < n; ++c) {  // fixed order: thread-count independent
      reaction -= on_sphere[c];
      moment -= (at[c] - t.pivot).cross(on_sphere[c]);
      friction_work_ += slip[c];
      count += touching[c];
      // Power the tool puts into the spheres at its contact points.
      if (touching[c]) t.work += on_sphere[c].dot(t.velocity_at(at[c])) * dt;
      const int a = t.candidates[c];
      const double depth = overlap[c] / p.radius[a];
      t.deepest_overlap = std::max(t.deepest_overlap, depth);
      if (depth > t.overlap_limit) report_tool_penetration(t, a, overlap[c]);
    }
    t.reaction = reaction;
    t.moment = moment;
    t.touching = count;
  }
}

void Simulation::move_tools() {
  for (auto& t : tools_) {
    if (t.free_rolling) {  // the contact moment about the axle turns the disc
      const double m = t.moment.dot(t.axis);
      const double bearing = t.angular_speed > 0.0 ? -t.bearing_moment
                             : t.angular_speed < 0.0
                                 ? t.bearing_moment
                                 : -std::clamp(m, -t.bearing_moment, t.bearing_moment);
      t.angular_speed += (m + bearing) / t.rolling_inertia * dt_;
    }
    const double travel = t.velocity.norm() * dt_ + std::abs(t.angular_speed) * dt_ * t.reach;
    if (travel > 0.5 * options_.skin) report_fast_tool(t, travel);
    t.pivot += t.velocity * dt_;
    t.angle += t.angular_speed * dt_;
    if (travel > 0.0) t.place_vertices();
  }
}

void Simulation::integrate_sphere(long a, double dt, double alpha, bool orient) {
  auto& p = particles_;
  Vec3 f = p.force[a], t = p.torque[a];
  Vec3 f_damp = Vec3::Zero(), t_damp = Vec3::Zero();
  if (alpha > 0.0) {
    // Cundall: oppose each velocity component's sign. The sign is that of the velocity at t,
    // v(t - dt/2) + a dt/2 (as Yade's NewtonIntegrator); the half-step velocity alone lags,
    // and near the stability limit, where it flips every step, it feeds energy in.
    const Vec3 v_now = p.velocity[a] + (0.5 * dt / p.mass[a]) * f;
    const Vec3 w_now = p.angular_velocity[a] + (0.5 * dt / p.inertia[a]) * t;
    for (int d = 0; d < 3; ++d) {
      const double v = v_now[d], w = w_now[d];
      f_damp[d] = -alpha * std::abs(f[d]) * ((v > 0) - (v < 0));
      t_damp[d] = -alpha * std::abs(t[d]) * ((w > 0) - (w < 0));
    }
    f += f_damp;
    t += t_damp;
  }
  const Vec3 v_before = p.velocity[a], w_before = p.angular_velocity[a];
  p.velocity[a] += f / p.mass[a] * dt;             // eqs. 3-4
  p.position[a] += p.velocity[a] * dt;             // eq. 5
  p.angular_velocity[a] += t / p.inertia[a] * dt;  // eqs. 6-7
  // Damping power at t, with the velocity at t as the mean of the two half steps.
  if (alpha > 0.0)
    damping_work_[a] -=
        0.5 * dt *
        (f_damp.dot(v_before + p.velocity[a]) + t_damp.dot(w_before + p.angular_velocity[a]));
  const Vec3 dtheta = p.angular_velocity[a] * dt;  // eq. 8
  p.total_rotation[a] += dtheta;
  if (orient) {
    const double angle = dtheta.norm();
    if (angle > 0.0)
      p.orientation[a] =
          (Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle)) * p.orientation[a])
              .normalized();
  }
}

void Simulation::integrate() {
  auto& p = particles_;
  const double dt = dt_;
  const double alpha = options_.local_damping;
  const bool orient = options_.track_orientation;
  const bool check_domain = !options_.domain.isEmpty();
  const bool listed = !asleep_.empty();  // sleepers are held where they are: not moved
  const int* list = active_.particles.data();
  const auto n = static_cast<long>(p.size());
  const auto visited = static_cast<long>(listed ? active_.particles.size() : p.size());
  // Blocks of spheres: all updated, then all checked. Measured 2 ns per sphere faster than
  // updating and checking each in turn (docs/performance.md, "Stop 20").
  constexpr long kBlock = 8;
  const long blocks = (visited + kBlock - 1) / kBlock;
  double max_disp2 = 0.0;
  long bad = n, outside = n;
#pragma omp parallel for schedule(guided, 32) if (visited > options_.parallel_threshold) \
    reduction(max                                                                        \
              : max_disp2) reduction(min                                                 \
                                     : bad, outside)
  for (long block = 0; block < blocks; ++block) {
    const long first = block * kBlock, last = std::min(visited, first + kBlock);
    for (long item = first; item < last; ++item) {
      const long a = listed ? list[item] : item;
      if (!p.fixed[a]) integrate_sphere(a, dt, alpha, orient);
    }
    for (long item = first; item < last; ++item) {
      const long a = listed ? list[item] : item;
      // Held spheres may be moved by a boundary condition: their displacement counts too.
      max_disp2 = std::max(max_disp2, (p.position[a] - position_at_rebuild_[a]).squaredNorm());
      if (p.fixed[a]) continue;
      const bool finite = p.position[a].allFinite() && p.velocity[a].allFinite() &&
                          p.angular_velocity[a].allFinite();
      if (!finite) bad = std::min(bad, a);
      if (check_domain && !options_.domain.contains(p.position[a])) outside = std::min(outside, a);
    }
  }
  if (bad < n) report_instability(static_cast<int>(bad), "has a non-finite state");
  if (outside < n) {
    if (!options_.freeze_escaped) report_instability(static_cast<int>(outside), "left the domain");
    freeze_escaped();
  }
  max_displacement_ = std::sqrt(max_disp2);
}

void Simulation::freeze_escaped() {
  auto& p = particles_;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.fixed[a] || options_.domain.contains(p.position[a])) continue;
    if (p.velocity[a].norm() > options_.escape_speed_limit)
      report_instability(static_cast<int>(a), "left the domain implausibly fast");
    p.fixed[a] = 1;
    escaped_energy_ += p.kinetic_energy(a);
    p.velocity[a].setZero();
    p.angular_velocity[a].setZero();
    ++escaped_;
  }
  if (escaped_ > options_.max_escaped_fraction * static_cast<double>(p.size()))
    report_instability(static_cast<int>(p.size()) - 1,
                       "is one of too many spheres leaving the domain");
}

void Simulation::report_instability(int a, const char* what) const {
  const auto& p = particles_;
  std::ostringstream s;
  s << "instability at step " << steps_ << " (t = " << time_ << " s): particle " << a << ' ' << what
    << " (position " << p.position[a].transpose() << ", speed " << p.velocity[a].norm()
    << " m/s). ";
  if (dt_ > dt_critical_)
    s << "Likely cause: the time step " << dt_ << " s exceeds the critical step " << dt_critical_
      << " s; lower time_step.safety or remove time_step.fixed.";
  else
    s << "dt = " << dt_ << " s is below the critical estimate " << dt_critical_
      << " s; likely cause: a very fast boundary or tool, or large initial overlaps.";
  throw InstabilityError(s.str());
}

namespace {
// Adds the time since the last call to one pass's total: one clock read per pass.
class PassClock {
 public:
  void lap(double& total) {
    const auto now = std::chrono::steady_clock::now();
    total += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};
}  // namespace

void Simulation::report_tool_penetration(const Tool& t, int sphere, double overlap) const {
  const auto& p = particles_;
  std::ostringstream s;
  s << "instability at step " << steps_ << " (t = " << time_ << " s): particle " << sphere << " is "
    << overlap * 1e3 << " mm deep in the tool, " << 100.0 * overlap / p.radius[sphere]
    << " % of its radius (tool.overlap_limit " << 100.0 * t.overlap_limit << " %; position "
    << p.position[sphere].transpose()
    << "). The rock resists the tool's prescribed motion beyond what the tool's contact "
       "stiffness ("
    << t.stiffness
    << " N/m) holds; a deeper sphere would be pushed out through the tool. Likely cause: a "
       "rock too strong under confinement for this depth; raise tool.stiffness_ratio (the "
       "tool's stiffness over the rock's k_n, default 1; for example 10) or tool.stiffness, or "
       "lower the depth.";
  throw InstabilityError(s.str());
}

void Simulation::report_fast_tool(const Tool& t, double travel) const {
  const double speed = t.velocity.norm();
  std::ostringstream s;
  s << "instability at step " << steps_ << " (t = " << time_ << " s): the tool's surface travels "
    << travel << " m per step, more than half the Verlet skin (" << options_.skin
    << " m; pivot speed " << speed
    << " m/s): contacts would be missed. Likely cause: a cutting or rotation speed far above the "
       "rock's wave speed; lower it or raise neighbor.skin.";
  throw InstabilityError(s.str());
}

void Simulation::report_fast_wall(const Wall& w) const {
  std::ostringstream s;
  s << "instability at step " << steps_ << " (t = " << time_ << " s): a wall moving at "
    << w.velocity.norm() << " m/s travels " << w.velocity.norm() * dt_
    << " m per step, more than half the Verlet skin (" << options_.skin
    << " m): contacts would be missed. Likely cause: a tool or platen far faster than the "
       "wave speed; lower its speed or raise neighbor.skin.";
  throw InstabilityError(s.str());
}

void Simulation::step() {
  PassClock clock;
  auto& t = pass_seconds_;
  if (needs_rebuild_) rebuild();
  if (!asleep_.empty() && active_.stale) refresh_active();
  if (initial_energy_ < 0.0)  // before any force acts: the budget's starting point
    initial_energy_ = particles_.kinetic_energy() + bond_energy() + contact_energy();
  clock.lap(t.rebuild);
  compute_bond_forces();
  break_bonds();
  clock.lap(t.bonds);
  compute_contact_forces();
  clock.lap(t.contacts);
  gather_forces();
  clock.lap(t.gather);
  compute_wall_forces();
  clock.lap(t.walls);
  if (!tools_.empty()) compute_tool_forces();
  clock.lap(t.tools);
  if (!anchors_.sphere.empty()) apply_anchors();  // after every other force: see v_now there
  clock.lap(t.walls);
  integrate();
  clock.lap(t.integrate);
  if (!tools_.empty()) move_tools();
  double wall_move = 0.0;
  for (auto& w : walls_) {
    if (w.servo.active) w.velocity = servo_velocity(w, dt_);
    const Vec3 d = w.velocity * dt_;
    if (d.norm() > 0.5 * options_.skin) report_fast_wall(w);
    boundary_work_ -= w.reaction.dot(d);  // the wall pushes the spheres with -reaction
    w.point += d;
    w.displacement += d;
    w.moved_since_rebuild += d;
    wall_move = std::max(wall_move, w.moved_since_rebuild.norm());
  }
  time_ += dt_;
  ++steps_;
  if (!tools_.empty() && max_displacement_ + tool_travel_excess() > 0.0) needs_rebuild_ = true;
  if (2.0 * max_displacement_ > options_.skin || max_displacement_ + wall_move > options_.skin ||
      options_.always_rebuild)
    needs_rebuild_ = true;
}

void Simulation::check_energy_balance() {
  const double kinetic = particles_.kinetic_energy();
  // Initial kinetic and elastic energy (overlapping unbonded spheres push apart) plus work in.
  const double budget = std::max(0.0, initial_energy_) + std::max(0.0, boundary_work());
  if (kinetic <= 1.1 * budget + 1e-30) return;
  std::ostringstream s;
  s << "instability at step " << steps_ << " (t = " << time_ << " s): the kinetic energy "
    << kinetic
    << " J exceeds the initial kinetic and elastic energy plus the work done by the boundaries ("
    << budget << " J). Likely cause: ";
  if (dt_ > dt_critical_)
    s << "the time step " << dt_ << " s exceeds the critical step " << dt_critical_
      << " s; lower time_step.safety or remove time_step.fixed.";
  else
    s << "a very fast boundary or large initial overlaps (dt = " << dt_ << " s, estimated "
      << "critical " << dt_critical_ << " s).";
  throw InstabilityError(s.str());
}

void Simulation::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

double Simulation::bond_energy() const {
  const auto& p = particles_;
  double e = 0.0;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    if (!bond_intact_[b]) continue;
    const Vec3 d = p.position[bonds_.j[b]] - p.position[bonds_.i[b]];
    const double u = d.norm() - bond_rest_[b];
    e += flat_joints() ? flat_joint_energy(options_.bond, options_.flat_joint.elements,
                                           flat_joint_rho_[b], u, flat_joint_[b])
                       : bond_brittle_energy(options_.bond, u, bonds_.shear[b]);
  }
  return e;
}

namespace {
template <class T>
std::size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
std::size_t bytes(const PairArrays& a) {
  return bytes(a.i) + bytes(a.j) + bytes(a.shear) + bytes(a.reach) + bytes(a.rolling) +
         bytes(a.force) + bytes(a.torque_i) + bytes(a.torque_j) + bytes(a.work);
}
}  // namespace

std::size_t Simulation::memory_bytes() const {
  const auto& p = particles_;
  std::size_t b = bytes(p.position) + bytes(p.velocity) + bytes(p.angular_velocity) +
                  bytes(p.force) + bytes(p.torque) + bytes(p.total_rotation) +
                  bytes(p.orientation) + bytes(p.radius) + bytes(p.mass) + bytes(p.inertia) +
                  bytes(p.fixed) + bytes(position_at_rebuild_) + bytes(damping_work_);
  b += bytes(bonds_) + bytes(bond_rest_) + bytes(bond_reduced_mass_) + bytes(bond_intact_) +
       bytes(bond_separated_) + bytes(bond_failure_) + bytes(bond_gather_start_) +
       bytes(bond_gather_) + bytes(flat_joint_) + bytes(flat_joint_rho_) +
       bytes(flat_joint_broken_now_) + bytes(flat_joint_released_);
  for (const auto& list : bonded_to_) b += bytes(list) + sizeof(list);
  b += bytes(contacts_) + bytes(contact_gather_start_) + bytes(contact_gather_);
  for (const auto& w : walls_) b += bytes(w.candidates) + bytes(w.shear);
  b += bytes(anchors_.sphere) + bytes(anchors_.rest) + bytes(anchors_.params);
  return b + bytes(breaks_);
}

double Simulation::contact_energy() const {
  const auto& p = particles_;
  double e = 0.0;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const double overlap =
        contacts_.reach[c] - (p.position[contacts_.j[c]] - p.position[contacts_.i[c]]).norm();
    if (overlap <= 0.0) continue;
    e += 0.5 * contact_.k_n * overlap * overlap +
         0.5 * contact_.k_T * contacts_.shear[c].squaredNorm();
    if (rolling_.coefficient > 0.0) {
      const double radius = rolling_radius(p.radius[contacts_.i[c]], p.radius[contacts_.j[c]]);
      e += 0.5 * contacts_.rolling[c].squaredNorm() / (rolling_.k_T * radius * radius);
    }
  }
  for (const auto& w : walls_)
    for (std::size_t c = 0; c < w.candidates.size(); ++c) {
      const int a = w.candidates[c];
      const double overlap = p.radius[a] - w.distance(p.position[a]);
      if (overlap > 0.0)
        e += 0.5 * w.stiffness * overlap * overlap +
             0.5 * w.shear_stiffness * w.shear[c].squaredNorm();
    }
  for (const auto& t : tools_)
    for (std::size_t c = 0; c < t.candidates.size(); ++c) {
      const int a = t.candidates[c];
      const auto g = t.candidate_contact(c, p.position[a], p.radius[a]);
      if (g.touching)
        e += 0.5 * t.stiffness * g.overlap * g.overlap +
             0.5 * t.shear_stiffness * t.shear[c].squaredNorm();
    }
  return e;
}

double Simulation::boundary_work() const {
  double w = boundary_work_;
  for (const auto& t : tools_) w += t.work;
  return w;
}

EnergyBudget Simulation::energy() const {
  EnergyBudget b;
  b.boundary_work = boundary_work();
  b.initial = std::max(0.0, initial_energy_);
  b.kinetic = particles_.kinetic_energy();
  b.bond_elastic = bond_energy();
  b.contact_elastic = contact_energy();
  for (double e : damping_work_) b.damping += e;
  b.friction = friction_work_;
  b.broken = broken_energy_;
  b.asleep = asleep_energy_;
  b.escaped = escaped_energy_;
  b.swept = swept_energy_;
  b.boundary_elastic = anchor_spring_energy();
  return b;
}

double EnergyBudget::balance_error() const {
  const double in = boundary_work + initial;
  const double out = kinetic + bond_elastic + contact_elastic + damping + friction + broken +
                     frozen() + boundary_elastic;
  return in > 0.0 ? (out - in) / in : 0.0;
}

int Simulation::touching_contacts() const {
  const auto& p = particles_;
  int n = 0;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const double reach = contacts_.reach[c];
    if ((p.position[contacts_.j[c]] - p.position[contacts_.i[c]]).squaredNorm() < reach * reach)
      ++n;
  }
  return n;
}

}  // namespace rockdem::kernel
