#pragma once
// Broad phase: a linked-cell grid to find close pairs in O(N), and the Verlet candidate list
// (pairs within a skin) built from it. The list is rebuilt only when some sphere or wall has
// moved more than half the skin since the last build, so between rebuilds no pair can come
// into contact without being on the list.
#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "kernel/parallel_ranges.hpp"
#include "kernel/vec.hpp"

namespace rockdem::kernel {

class CellGrid {
 public:
  /// Bins spheres into cubic cells no smaller than cell_size [m]; throws
  /// std::invalid_argument unless cell_size is finite and > 0 (or there are no spheres).
  CellGrid(std::span<const Vec3> position, double cell_size);

  /// Calls f(i, j) for every j > i in the cells around i.
  template <class F>
  void for_each_nearby(std::span<const Vec3> position, int i, F&& f) const {
    const auto c = cell_of(position[i]);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = c[2] + dz;
      if (z < 0 || z >= dims_[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = c[1] + dy;
        if (y < 0 || y >= dims_[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = c[0] + dx;
          if (x < 0 || x >= dims_[0]) continue;
          const int cell = (z * dims_[1] + y) * dims_[0] + x;
          for (int k = start_[cell]; k < start_[cell + 1]; ++k)
            if (sorted_[k] > i) f(i, sorted_[k]);
        }
      }
    }
  }

 private:
  std::array<int, 3> cell_of(const Vec3& x) const {
    std::array<int, 3> c;
    for (int d = 0; d < 3; ++d) {
      // Clamped in double before the conversion, so that no value (NaN included) overflows.
      const double s = (x[d] - origin_[d]) / size_;
      c[d] = s >= 1.0 ? static_cast<int>(std::min(s, static_cast<double>(dims_[d] - 1))) : 0;
    }
    return c;
  }
  Vec3 origin_;
  double size_;
  std::array<int, 3> dims_;
  std::vector<int> start_;
  std::vector<int> sorted_;
};

/// All pairs i < j with centre distance < r_i + r_j + margin [m], sorted by (i, j). Searched on
/// the threads from more than parallel_threshold spheres; the list is the same either way.
std::vector<std::pair<int, int>> close_pairs(std::span<const Vec3> position,
                                             std::span<const double> radius, double margin,
                                             long parallel_threshold = kDefaultParallelThreshold);

}  // namespace rockdem::kernel
