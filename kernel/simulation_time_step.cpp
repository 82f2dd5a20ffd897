// The critical time step of a simulation, re-estimated at every neighbour build.
#include <algorithm>
#include <cmath>
#include <vector>

#include "kernel/law_rolling_resistance.hpp"
#include "kernel/simulation.hpp"
#include "kernel/time_step.hpp"

namespace rockdem::kernel {

double Simulation::element_max_frequency() const {
  const auto& p = particles_;
  std::vector<InteractionStiffness> list;
  list.reserve(intact_bonds_ + contacts_.size());
  const double k_n = options_.bond.k_n, k_T = options_.bond.k_T;
  // The lever of a pair is its centre distance shared in proportion to the radii: longer than
  // the radius for a pair bonded across a gap. It is taken at the bond's rest length and at a
  // contact's reach (where it touches), never shorter than the radius: fixed for a pair, so
  // the step does not depend on when the lists are built, and an upper bound while an overlap
  // grows (a bond stretches by its breaking strain at most, under 1 %).
  auto sphere_pair = [&](int i, int j, double length, double k_roll) {
    const double stretch = std::max(1.0, length / (p.radius[i] + p.radius[j]));
    return InteractionStiffness{i,     j, k_n, k_T, stretch * p.radius[i], stretch * p.radius[j],
                                k_roll};
  };
  // A flat joint's elements add a bending spring k_n rho^2 / 2 and a twisting one k_T rho^2 on
  // the relative rotation; the larger stands for both (the twist is not coupled to the shear,
  // so this bounds its mode too).
  auto flat_joint_roll = [&](std::size_t b) {
    if (!flat_joints()) return 0.0;
    const auto springs = flat_joint_rotational_stiffness(options_.bond, flat_joint_rho_[b]);
    return std::max(springs.bending, springs.twisting);
  };
  for (std::size_t b = 0; b < bonds_.size(); ++b)
    if (bond_intact_[b])
      list.push_back(sphere_pair(bonds_.i[b], bonds_.j[b], bond_rest_[b], flat_joint_roll(b)));
  const bool rolling = options_.rolling_friction > 0.0;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const int i = contacts_.i[c], j = contacts_.j[c];
    const double r = rolling_radius(p.radius[i], p.radius[j]);
    list.push_back(sphere_pair(i, j, contacts_.reach[c], rolling ? k_T * r * r : 0.0));
  }
  // Walls and tools touch a sphere within its radius: the radius bounds the lever.
  for (const auto& w : walls_)
    for (int a : w.candidates) list.push_back({a, -1, w.stiffness, w.shear_stiffness, p.radius[a]});
  for (const auto& t : tools_)
    for (int a : t.candidates) list.push_back({a, -1, t.stiffness, t.shear_stiffness, p.radius[a]});
  // An anchor acts at the centre: a spring to ground with no lever, so no rotational mode.
  for (std::size_t k = 0; k < anchors_.sphere.size(); ++k)
    list.push_back({anchors_.sphere[k], -1, anchors_.params[k].stiffness.maxCoeff(), 0.0, 0.0});
  // The spectral estimate is taken relative to the element bound (update_time_step).
  const auto estimate = options_.estimate == TimeStepEstimate::kPair ? TimeStepEstimate::kPair
                                                                     : TimeStepEstimate::kElement;
  return estimate_max_frequency(list, p.mass, p.inertia, estimate);
}

std::vector<LinearInteraction> Simulation::linear_interactions() const {
  const auto& p = particles_;
  const double k_n = options_.bond.k_n, k_T = options_.bond.k_T;
  // Pairs of two held spheres have no mode. Sleepers count as moving: they wake between
  // builds, and estimating again at each wake cost more than it saved (docs/cutting.md,
  // "Stop 48").
  auto held = [&](int a) { return p.fixed[a] != 0; };
  std::vector<LinearInteraction> list;
  list.reserve(intact_bonds_ + contacts_.size());
  auto sphere_pair = [&](int i, int j, double k_roll_factor) {
    LinearInteraction s;
    s.i = i;
    s.j = j;
    const Vec3 d = p.position[j] - p.position[i];
    const double distance = d.norm();
    s.normal = distance > 0.0 ? Vec3(d / distance) : Vec3::UnitX();
    s.arm_i = distance * p.radius[i] / (p.radius[i] + p.radius[j]);
    s.arm_j = distance - s.arm_i;
    s.k_n = k_n;
    s.k_T = k_T;
    const double rolling = rolling_radius(p.radius[i], p.radius[j]);
    s.k_roll = k_roll_factor * k_T * rolling * rolling;
    return s;
  };
  for (std::size_t b = 0; b < bonds_.size(); ++b)
    if (bond_intact_[b] && !(held(bonds_.i[b]) && held(bonds_.j[b]))) {
      LinearInteraction s = sphere_pair(bonds_.i[b], bonds_.j[b], 0.0);
      if (flat_joints()) {  // the intact interface's bending and twisting springs
        const auto springs = flat_joint_rotational_stiffness(options_.bond, flat_joint_rho_[b]);
        s.k_roll = springs.bending;
        s.k_twist = springs.twisting;
      }
      list.push_back(s);
    }
  // Every listed pair counts, touching or not: one that closes before the next build must not
  // find the step too long. That makes the estimate an upper bound over the list's contacts.
  const double rolling = options_.rolling_friction > 0.0 ? 1.0 : 0.0;
  for (std::size_t c = 0; c < contacts_.size(); ++c)
    if (!(held(contacts_.i[c]) && held(contacts_.j[c])))
      list.push_back(sphere_pair(contacts_.i[c], contacts_.j[c], rolling));
  for (const auto& w : walls_)
    for (int a : w.candidates) {
      if (held(a)) continue;
      LinearInteraction s;
      s.i = a;
      s.normal = -w.normal;
      s.arm_i = std::max(0.0, std::min(p.radius[a], w.distance(p.position[a])));
      s.k_n = w.stiffness;
      s.k_T = w.shear_stiffness;
      list.push_back(s);
    }
  for (const auto& t : tools_)
    for (std::size_t c = 0; c < t.candidates.size(); ++c) {
      const int a = t.candidates[c];
      if (held(a)) continue;
      const auto contact = t.candidate_contact(c, p.position[a], p.radius[a]);
      LinearInteraction s;
      s.i = a;
      s.normal = contact.normal;
      s.arm_i = std::max(0.0, std::min(p.radius[a], contact.distance));
      s.k_n = t.stiffness;
      s.k_T = t.shear_stiffness;
      list.push_back(s);
    }
  // An anchor's springs act at the centre along x, y and z.
  for (std::size_t k = 0; k < anchors_.sphere.size(); ++k)
    for (int axis = 0; axis < 3; ++axis) {
      if (held(anchors_.sphere[k])) continue;
      LinearInteraction s;
      s.i = anchors_.sphere[k];
      s.normal = Vec3::Unit(axis);
      s.k_n = anchors_.params[k].stiffness[axis];
      list.push_back(s);
    }
  return list;
}

void Simulation::estimate_spectral_ratio(double element_omega) {
  SpectralOptions spectral;
  spectral.parallel_threshold = options_.parallel_threshold;
  last_spectral_ = spectral_max_frequency(linear_interactions(), particles_.mass,
                                          particles_.inertia, particles_.fixed, spectral);
  // Taken as a ratio to the element bound, rounded up to 1/1024: a last-bit difference in the
  // Lanczos sums then cannot change the step, so runs that Huang's scaling makes the same
  // motion (a calibration's probes at other k_n and R_n) stay so step for step, as with the
  // bound alone (Scaling.StrengthsScaleAtAFixedBreakingStretch).
  spectral_ratio_ = std::ceil(last_spectral_.omega / element_omega * 1024.0) / 1024.0;
  builds_since_spectral_ = 0;
  auto& r = spectral_record_;
  r.ratio_min = r.estimates == 0 ? spectral_ratio_ : std::min(r.ratio_min, spectral_ratio_);
  r.ratio_max = std::max(r.ratio_max, spectral_ratio_);
  r.last_build = rebuilds_;
  ++r.estimates;
}

void Simulation::update_time_step() {
  double omega = element_max_frequency();
  if (options_.estimate == TimeStepEstimate::kSpectral && omega > 0.0) {
    if (spectral_ratio_ <= 0.0 || ++builds_since_spectral_ >= options_.spectral_interval)
      estimate_spectral_ratio(omega);
    omega *= spectral_ratio_;
  }
  // The anchors' dashpots do not lower it: they act on the implicit velocity at t
  // (apply_anchors), which keeps the central difference's limit 2 / omega.
  dt_critical_ =
      kernel::critical_time_step(omega, options_.viscous_damping, options_.local_damping);
  if (options_.fixed_time_step > 0.0)
    dt_ = options_.fixed_time_step;
  else if (std::isfinite(dt_critical_))
    dt_ = options_.time_step_safety * dt_critical_;
  else if (dt_ <= 0.0)
    dt_ = 1e-6;  // nothing interacts yet: any step is stable; refined at the next rebuild
}

}  // namespace rockdem::kernel
