#include "cutting/damage_zone.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rockdem::cutting {
namespace {
// The value that 95 % of the samples do not exceed (nearest rank).
double percentile95(std::vector<double> v) {
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size())));
  const auto k = v.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(rank, 1) - 1);
  std::nth_element(v.begin(), k, v.end());
  return *k;
}
}  // namespace

DamageZone measure_damage_zone(const std::vector<kernel::BondBreak>& breaks,
                               const std::vector<double>& tracks, const BlockConfig& block,
                               double side_layer, double bottom_layer) {
  DamageZone d;
  d.breaks = static_cast<int>(breaks.size());
  if (breaks.empty() || tracks.empty()) return d;
  std::vector<double> lateral, depth;
  lateral.reserve(breaks.size());
  depth.reserve(breaks.size());
  double outermost = 0.0, lowest = std::numeric_limits<double>::infinity();
  for (const auto& b : breaks) {
    const double y = b.position.y(), z = b.position.z();
    double nearest = std::numeric_limits<double>::infinity();
    for (double track : tracks) nearest = std::min(nearest, std::abs(y - track));
    lateral.push_back(nearest);
    depth.push_back(block.height - z);
    outermost = std::max(outermost, std::abs(y));
    lowest = std::min(lowest, z);
  }
  d.lateral_p95 = percentile95(lateral);
  d.lateral_max = *std::max_element(lateral.begin(), lateral.end());
  d.depth_p95 = percentile95(depth);
  d.depth_max = *std::max_element(depth.begin(), depth.end());
  const double held_side = block.hold_sides ? side_layer : 0.0;
  d.side_clearance = 0.5 * block.width - held_side - outermost;
  d.bottom_clearance = lowest - bottom_layer;
  return d;
}

}  // namespace rockdem::cutting
