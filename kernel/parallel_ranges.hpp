#pragma once
// How the kernel's loops go on the threads: one threshold below which a loop stays serial,
// and contiguous ranges, one a thread, whose results joined in range order are the serial
// loop's. Kept in one place so that every loop starts its threads at the same size.
#include <omp.h>

#include <algorithm>
#include <vector>

namespace rockdem::kernel {

/// Loops over fewer items than this run on one thread [items]: a parallel region costs a few
/// microseconds, the work of a few hundred sphere updates. 1,024 measured 1.4x faster than
/// 4,096 on a 3,900-sphere cutting block and no slower than 256 (docs/performance.md). No
/// result depends on it.
inline constexpr long kDefaultParallelThreshold = 1024;

/// The number of ranges a loop over n items is split into: one a thread when n exceeds the
/// threshold, else one.
inline int range_count(long n, long threshold) {
  return n > threshold ? std::max(1, omp_get_max_threads()) : 1;
}

/// The starts of `ranges` contiguous ranges that cover [0, n) in order, as even as integers
/// allow: range c is [start[c], start[c + 1]), and start has ranges + 1 entries.
inline std::vector<long> contiguous_ranges(long n, int ranges) {
  std::vector<long> start(ranges + 1);
  for (int c = 0; c <= ranges; ++c) start[c] = n * c / ranges;
  return start;
}

}  // namespace rockdem::kernel
