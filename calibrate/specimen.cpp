#include "calibrate/specimen.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <tuple>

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

namespace {

void reorder(Packing& p, const std::vector<std::size_t>& order) {
  Packing sorted;
  for (std::size_t i : order) {
    sorted.position.push_back(p.position[i]);
    sorted.radius.push_back(p.radius[i]);
  }
  p = std::move(sorted);
}

// Integer cell coordinates of each sphere in cells of 2 r_max.
std::vector<std::array<std::uint64_t, 3>> cell_keys(const Packing& p) {
  const double cell = 2.0 * *std::max_element(p.radius.begin(), p.radius.end());
  Vec3 lo = p.position[0];
  for (const auto& x : p.position) lo = lo.cwiseMin(x);
  std::vector<std::array<std::uint64_t, 3>> key(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d)
      key[i][d] = static_cast<std::uint64_t>((p.position[i][d] - lo[d]) / cell);
  return key;
}

// Spreads the low 21 bits of v to every third bit.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

template <class Less>
void sort_by(Packing& p, Less less) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), less);
  reorder(p, order);
}

}  // namespace

std::uint64_t morton_code(std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  return spread_bits(x) | spread_bits(y) << 1 | spread_bits(z) << 2;
}

void sort_spatially(Packing& p) {
  if (p.size() < 2) return;
  const auto key = cell_keys(p);
  sort_by(p, [&](std::size_t a, std::size_t b) {
    return std::tie(key[a][2], key[a][1], key[a][0]) < std::tie(key[b][2], key[b][1], key[b][0]);
  });
}

void sort_morton(Packing& p) {
  if (p.size() < 2) return;
  const auto key = cell_keys(p);
  std::vector<std::uint64_t> code(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) code[i] = morton_code(key[i][0], key[i][1], key[i][2]);
  sort_by(p, [&](std::size_t a, std::size_t b) { return code[a] < code[b]; });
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

// Counts in messages come from estimates that a hostile or mistyped config can make
// astronomically large (or infinite): converting those to an integer type is undefined.
std::string format_count(double n) {
  if (!std::isfinite(n)) return "unboundedly many";
  if (n < 1e15) return std::to_string(static_cast<long long>(n));
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", n);
  return text;
}

}  // namespace

std::string memory_problem(double n) {
  const double memory = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGE_SIZE);
  if (n * kBytesPerParticle <= 0.8 * memory) return "";
  return "the specimen would need about " + format_count(n) + " particles (" +
         format_count(n * kBytesPerParticle / 1e9) +
         " GB), more than this machine's memory allows (" +
         format_count(0.8 * memory / kBytesPerParticle) +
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
  measure_coordination(s.packing, s.container, c.radius, &s.report);
  switch (c.order) {
    case ParticleOrder::kCellSlabs:
      sort_spatially(s.packing);
      break;
    case ParticleOrder::kMorton:
      sort_morton(s.packing);
      break;
    case ParticleOrder::kShuffled:
      shuffle(s.packing, c.seed);
      break;
  }
  return s;
}

}  // namespace rockdem::calibrate
