#include "kernel/neighbor_list.hpp"

#include <limits>
#include <stdexcept>

namespace rockdem::kernel {

CellGrid::CellGrid(std::span<const Vec3> position, double cell_size) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = -lo;
  for (const auto& x : position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  if (position.empty()) lo = hi = Vec3::Zero();
  const bool usable = cell_size > 0.0 && std::isfinite(cell_size);
  if (!usable && !position.empty())
    throw std::invalid_argument("CellGrid: the cell size must be finite and > 0");
  origin_ = lo;
  size_ = usable ? cell_size : 1.0;
  // Keep the grid at most ~4 cells per sphere so sparse scenes do not allocate huge grids.
  // Counted in double: a far-flung sphere must not overflow an int before the grid coarsens.
  const double max_cells = 4.0 * static_cast<double>(position.size()) + 64.0;
  for (;;) {
    std::array<double, 3> cells{};
    double total = 1.0;
    for (int d = 0; d < 3; ++d) {
      const double span = (hi[d] - lo[d]) / size_;  // infinite or NaN: one cell
      cells[d] = std::isfinite(span) ? std::max(1.0, std::floor(span) + 1.0) : 1.0;
      total *= cells[d];
    }
    if (total <= max_cells) {
      for (int d = 0; d < 3; ++d) dims_[d] = static_cast<int>(cells[d]);
      break;
    }
    size_ *= 1.25;
  }
  const int cells = dims_[0] * dims_[1] * dims_[2];
  start_.assign(cells + 1, 0);
  std::vector<int> cell(position.size());
  for (std::size_t i = 0; i < position.size(); ++i) {
    const auto c = cell_of(position[i]);
    cell[i] = (c[2] * dims_[1] + c[1]) * dims_[0] + c[0];
    ++start_[cell[i] + 1];
  }
  for (int c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  sorted_.resize(position.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < position.size(); ++i) sorted_[fill[cell[i]]++] = static_cast<int>(i);
}

std::vector<std::pair<int, int>> close_pairs(std::span<const Vec3> position,
                                             std::span<const double> radius, double margin,
                                             long parallel_threshold) {
  double r_max = 0.0;
  for (double r : radius) r_max = std::max(r_max, r);
  CellGrid grid(position, 2.0 * r_max + margin);
  // One contiguous range of first spheres a thread, each sorted: joined in order they are
  // the sorted list of all pairs whatever the number of threads.
  const long n = static_cast<long>(position.size());
  const int chunks = range_count(n, parallel_threshold);
  const std::vector<long> start = contiguous_ranges(n, chunks);
  std::vector<std::vector<std::pair<int, int>>> found(chunks);
#pragma omp parallel for schedule(static, 1) if (chunks > 1)
  for (int c = 0; c < chunks; ++c) {
    auto& pairs = found[c];
    for (long i = start[c]; i < start[c + 1]; ++i)
      grid.for_each_nearby(position, static_cast<int>(i), [&](int a, int j) {
        const double reach = radius[a] + radius[j] + margin;
        if ((position[j] - position[a]).squaredNorm() < reach * reach) pairs.emplace_back(a, j);
      });
    std::sort(pairs.begin(), pairs.end());
  }
  std::vector<std::pair<int, int>> pairs = std::move(found[0]);
  for (int c = 1; c < chunks; ++c) pairs.insert(pairs.end(), found[c].begin(), found[c].end());
  return pairs;
}

}  // namespace rockdem::kernel
