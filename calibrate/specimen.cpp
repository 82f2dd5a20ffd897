#include "calibrate/specimen.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>

#include "io/errors.hpp"

namespace rockdem::calibrate {

double estimate_particle_count(const SpecimenConfig& c) {
  const double r = c.radius;
  if (c.packing == PackingKind::kSimpleCubic) return c.container.volume() / std::pow(2.0 * r, 3);
  const double q = c.radius_ratio, r_min = 2.0 * r / (1.0 + q), r_max = q * r_min;
  const double mean_r3 =
      q > 1.0 ? (std::pow(r_max, 4) - std::pow(r_min, 4)) / (4.0 * (r_max - r_min)) : r * r * r;
  return c.solid_fraction * c.container.volume() / (4.0 / 3.0 * std::numbers::pi * mean_r3);
}

void shuffle(Packing& p, std::uint64_t seed) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  Packing shuffled;
  for (std::size_t i : order) {
    shuffled.position.push_back(p.position[i]);
    shuffled.radius.push_back(p.radius[i]);
  }
  p = std::move(shuffled);
}

void sort_spatially(Packing& p) {
  if (p.size() < 2) return;
  const double cell = 2.0 * *std::max_element(p.radius.begin(), p.radius.end());
  Vec3 lo = p.position[0];
  for (const auto& x : p.position) lo = lo.cwiseMin(x);
  std::vector<std::array<long, 3>> key(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d) key[i][d] = static_cast<long>((p.position[i][d] - lo[d]) / cell);
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(key[a][2], key[a][1], key[a][0]) < std::tie(key[b][2], key[b][1], key[b][0]);
  });
  Packing sorted;
  for (std::size_t i : order) {
    sorted.position.push_back(p.position[i]);
    sorted.radius.push_back(p.radius[i]);
  }
  p = std::move(sorted);
}

namespace {

Specimen import_packing(const SpecimenConfig& c) {
  Specimen s;
  s.packing = read_packing_text(c.file);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  double sum_r = 0.0;
  for (std::size_t i = 0; i < s.packing.size(); ++i) {
    const Vec3 r = Vec3::Constant(s.packing.radius[i]);
    lo = lo.cwiseMin(s.packing.position[i] - r);
    hi = hi.cwiseMax(s.packing.position[i] + r);
    sum_r += s.packing.radius[i];
  }
  // Centre the section on the axis and put the bottom at z = 0: the platens then sit at the
  // packing's extremes.
  const Vec3 shift(-0.5 * (lo[0] + hi[0]), -0.5 * (lo[1] + hi[1]), -lo[2]);
  for (auto& x : s.packing.position) x += shift;
  const Vec3 size = hi - lo;
  s.container = c.container;
  s.container.flat_angle = 0.0;
  s.container.height = size[2];
  s.container.diameter = std::max(size[0], size[1]);
  s.container.width = size[0];
  s.container.thickness = s.container.shape == Shape::kPrism ? size[0] : size[1];
  s.mean_radius = sum_r / s.packing.size();
  measure_packing(s.packing, s.container, s.mean_radius, &s.report);
  return s;
}

}  // namespace

std::string memory_problem(double n) {
  const double memory = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGE_SIZE);
  if (n * kBytesPerParticle <= 0.8 * memory) return "";
  return "the specimen would need about " + std::to_string(static_cast<long long>(n)) +
         " particles (" + std::to_string(static_cast<long long>(n * kBytesPerParticle / 1e9)) +
         " GB), more than this machine's memory allows (" +
         std::to_string(static_cast<long long>(0.8 * memory / kBytesPerParticle)) +
         " particles); use a larger radius or a smaller specimen";
}

Specimen build_specimen(const SpecimenConfig& c, const std::string& config_file) {
  if (c.packing == PackingKind::kFile) return import_packing(c);
  if (const std::string problem = memory_problem(estimate_particle_count(c)); !problem.empty())
    throw io::InputError(config_file + ": key 'specimen.radius': " + problem);
  Specimen s;
  s.mean_radius = c.radius;
  if (c.packing == PackingKind::kSimpleCubic) {
    s.packing = generate_simple_cubic(c.container, c.radius, &s.container);
    measure_packing(s.packing, s.container, c.radius, &s.report);
    return s;
  }
  RandomPackingOptions o;
  o.radius_ratio = c.radius_ratio;
  o.solid_fraction = c.solid_fraction;
  o.seed = c.seed;
  Packing unit = cached_random_packing(c.container.scaled(1.0 / c.radius), o, &s.report);
  for (auto& x : unit.position) x *= c.radius;
  for (auto& r : unit.radius) r *= c.radius;
  s.packing = std::move(unit);
  s.container = c.container;
  if (c.spatial_order)
    sort_spatially(s.packing);
  else
    shuffle(s.packing, c.seed);
  return s;
}

}  // namespace rockdem::calibrate
