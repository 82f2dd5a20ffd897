#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "calibrate/packing.hpp"
#include "kernel/neighbor_list.hpp"
#include "kernel/splitmix64.hpp"

namespace rockdem::calibrate {

const char* shape_name(Shape s) {
  switch (s) {
    case Shape::kCylinder:
      return "cylinder";
    case Shape::kDisc:
      return "disc";
    case Shape::kPrism:
      return "prism";
    case Shape::kBox:
      return "box";
  }
  return "?";
}

double Container::flat_half_height() const { return 0.5 * diameter * std::cos(0.5 * flat_angle); }

double Container::volume() const {
  const double R = 0.5 * diameter;
  switch (shape) {
    case Shape::kCylinder:
      return std::numbers::pi * R * R * height;
    case Shape::kDisc: {
      const double a = 0.5 * flat_angle;  // each flat removes a circular segment
      const double segment = R * R * (a - std::sin(a) * std::cos(a));
      return (std::numbers::pi * R * R - 2.0 * segment) * height;
    }
    case Shape::kPrism:
      return width * width * height;
    case Shape::kBox:
      return width * thickness * height;
  }
  return 0.0;
}

Container Container::scaled(double f) const {
  Container c = *this;
  c.diameter *= f;
  c.width *= f;
  c.thickness *= f;
  c.height *= f;
  return c;
}

void Container::confine(Vec3& x, double r) const {
  x[2] = std::clamp(x[2], r, std::max(r, height - r));
  if (shape == Shape::kCylinder || shape == Shape::kDisc) {
    const double R = 0.5 * diameter - r;
    const double rho = std::hypot(x[0], x[1]);
    if (rho > R && rho > 0.0) {
      x[0] *= R / rho;
      x[1] *= R / rho;
    }
    if (shape == Shape::kDisc && flat_angle > 0.0) {
      const double h = flat_half_height() - r;
      x[1] = std::clamp(x[1], -h, h);
    }
  } else {
    const double hx = 0.5 * width - r;
    const double hy = 0.5 * (shape == Shape::kPrism ? width : thickness) - r;
    x[0] = std::clamp(x[0], -hx, hx);
    x[1] = std::clamp(x[1], -hy, hy);
  }
}

double Container::wall_distance(const Vec3& x) const {
  double d = std::min(x[2], height - x[2]);
  if (shape == Shape::kCylinder || shape == Shape::kDisc) {
    d = std::min(d, 0.5 * diameter - std::hypot(x[0], x[1]));
    if (shape == Shape::kDisc && flat_angle > 0.0)
      d = std::min(d, flat_half_height() - std::abs(x[1]));
  } else {
    const double wy = shape == Shape::kPrism ? width : thickness;
    d = std::min({d, 0.5 * width - std::abs(x[0]), 0.5 * wy - std::abs(x[1])});
  }
  return d;
}

Vec3 Container::point_inside(const Vec3& u, double r) const {
  Vec3 x;
  x[2] = r + u[2] * (height - 2.0 * r);
  if (shape == Shape::kCylinder || shape == Shape::kDisc) {
    const double R = 0.5 * diameter - r;
    const double rho = R * std::sqrt(u[0]), phi = 2.0 * std::numbers::pi * u[1];
    x[0] = rho * std::cos(phi);
    x[1] = rho * std::sin(phi);
  } else {
    const double wy = shape == Shape::kPrism ? width : thickness;
    x[0] = (u[0] - 0.5) * (width - 2.0 * r);
    x[1] = (u[1] - 0.5) * (wy - 2.0 * r);
  }
  confine(x, r);
  return x;
}

namespace {

// The splitmix64 sequence: the mixer applied to a counter that steps by its own increment.
struct Random {
  std::uint64_t state;
  double uniform() {
    const double u = kernel::unit_interval(kernel::splitmix64(state));
    state += 0x9e3779b97f4a7c15ULL;
    return u;
  }
};

// Gradient of the overlap energy sum 1/2 (overlap)^2 over sphere pairs and the container.
struct OverlapEnergy {
  const Container& container;
  const std::vector<double>& r;
  std::vector<std::pair<int, int>> pairs;
  std::vector<Vec3> anchor;  // positions when the pair list was built
  double margin;

  void rebuild(const std::vector<Vec3>& x) {
    pairs = kernel::close_pairs(x, r, margin);
    anchor = x;
  }
  bool stale(const std::vector<Vec3>& x) const {
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      worst = std::max(worst, (x[i] - anchor[i]).squaredNorm());
    return 4.0 * worst > margin * margin;
  }
  // Returns the largest overlap.
  double force(const std::vector<Vec3>& x, std::vector<Vec3>& f) const {
    std::fill(f.begin(), f.end(), Vec3::Zero());
    double worst = 0.0;
    for (auto [i, j] : pairs) {
      const Vec3 d = x[j] - x[i];
      const double reach = r[i] + r[j], dist2 = d.squaredNorm();
      if (dist2 >= reach * reach) continue;
      const double dist = std::sqrt(dist2), overlap = reach - dist;
      worst = std::max(worst, overlap);
      const Vec3 push = overlap * (dist > 0.0 ? Vec3(d / dist) : Vec3::UnitX());
      f[i] -= push;
      f[j] += push;
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      Vec3 inside = x[i];
      container.confine(inside, r[i]);
      const Vec3 push = inside - x[i];
      worst = std::max(worst, push.norm());
      f[i] += push;
    }
    return worst;
  }
};

// FIRE minimisation (Bitzek et al. 2006) of the overlap energy, unit masses.
int relax_fire(std::vector<Vec3>& x, OverlapEnergy& energy, double tolerance, int max_steps) {
  const std::size_t n = x.size();
  std::vector<Vec3> v(n, Vec3::Zero()), f(n);
  double dt = 0.05, alpha = 0.1;
  const double dt_max = 0.2;
  int since_negative = 0, step = 0;
  energy.rebuild(x);
  double worst = energy.force(x, f);
  for (; step < max_steps && worst > tolerance; ++step) {
    double power = 0.0, vv = 0.0, ff = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      power += f[i].dot(v[i]);
      vv += v[i].squaredNorm();
      ff += f[i].squaredNorm();
    }
    if (power > 0.0) {
      const double mix = ff > 0.0 ? std::sqrt(vv / ff) : 0.0;
      for (std::size_t i = 0; i < n; ++i) v[i] = (1.0 - alpha) * v[i] + alpha * mix * f[i];
      if (++since_negative > 5) {
        dt = std::min(dt * 1.1, dt_max);
        alpha *= 0.99;
      }
    } else {
      for (auto& vi : v) vi.setZero();
      dt *= 0.5;
      alpha = 0.1;
      since_negative = 0;
    }
    for (std::size_t i = 0; i < n; ++i) {  // semi-implicit Euler, as in FIRE
      v[i] += f[i] * dt;
      x[i] += v[i] * dt;
    }
    if (energy.stale(x)) energy.rebuild(x);
    worst = energy.force(x, f);
  }
  return step;
}

}  // namespace

Packing generate_random_packing(const Container& c, const RandomPackingOptions& o,
                                PackingReport* report) {
  const auto start = std::chrono::steady_clock::now();
  const double r_min = 2.0 / (1.0 + o.radius_ratio), r_max = o.radius_ratio * r_min;
  const double mean_r3 = o.radius_ratio > 1.0
                             ? (std::pow(r_max, 4) - std::pow(r_min, 4)) / (4.0 * (r_max - r_min))
                             : 1.0;
  const double mean_volume = 4.0 / 3.0 * std::numbers::pi * mean_r3;
  const auto n =
      static_cast<std::size_t>(std::llround(o.solid_fraction * c.volume() / mean_volume));
  Random rng{o.seed * 0x2545F4914F6CDD1DULL + 17};
  Packing p;
  p.radius.resize(n);
  p.position.resize(n);
  for (auto& r : p.radius) r = r_min + (r_max - r_min) * rng.uniform();
  for (std::size_t i = 0; i < n; ++i) {
    // Drawn one by one: the order of a call's arguments is unspecified (g++ went right to left,
    // clang++ left to right, and their packings differed). This is g++'s order, so packings,
    // references and shipped parameter files made with it stay valid.
    const double uz = rng.uniform(), uy = rng.uniform(), ux = rng.uniform();
    const Vec3 u(ux, uy, uz);
    p.position[i] = c.point_inside(u, p.radius[i]);
  }
  OverlapEnergy energy{c, p.radius, {}, {}, 0.3 * r_min};
  int steps = relax_fire(p.position, energy, o.overlap_tolerance, o.max_sweeps);
  if (report) {
    measure_packing(p, c, 1.0, report);
    report->relaxation_sweeps = steps;
    report->generation_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return p;
}

void measure_coordination(const Packing& p, const Container& c, double mean_radius,
                          PackingReport* report) {
  if (p.size() == 0) return;
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  std::vector<int> neighbours(p.size(), 0);
  for (auto [i, j] : kernel::close_pairs(p.position, p.radius, kCoordinationGap * r_max)) {
    const double mean_r = 0.5 * (p.radius[i] + p.radius[j]);
    const double gap = (p.position[j] - p.position[i]).norm() - 2.0 * mean_r;
    if (gap < kCoordinationGap * mean_r) {
      ++neighbours[i];
      ++neighbours[j];
    }
  }
  long all = 0, bulk = 0;
  int in_bulk = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    all += neighbours[i];
    if (c.wall_distance(p.position[i]) < kBulkSkin * mean_radius) continue;
    bulk += neighbours[i];
    ++in_bulk;
  }
  report->coordination = static_cast<double>(all) / static_cast<double>(p.size());
  report->bulk_coordination = in_bulk ? static_cast<double>(bulk) / in_bulk : 0.0;
  report->bulk_spheres = in_bulk;
}

void measure_packing(const Packing& p, const Container& c, double mean_radius,
                     PackingReport* report) {
  double solid = 0.0, overlap_sum = 0.0, overlap_max = 0.0;
  int touching = 0;
  for (double r : p.radius) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  for (auto [i, j] : kernel::close_pairs(p.position, p.radius, 0.0)) {
    const double o = p.radius[i] + p.radius[j] - (p.position[j] - p.position[i]).norm();
    overlap_sum += o;
    overlap_max = std::max(overlap_max, o);
    ++touching;
  }
  report->porosity = 1.0 - solid / c.volume();
  report->mean_overlap = touching ? overlap_sum / touching / mean_radius : 0.0;
  report->max_overlap = overlap_max / mean_radius;
  measure_coordination(p, c, mean_radius, report);
}

}  // namespace rockdem::calibrate
