#pragma once
// Moving 3-vectors and scalars of eight items between memory and the AVX lane types by register
// shuffles. Going through a stack array written by scalar stores and read by vector loads (as
// LaneVec3::gather does for the SSE2 lanes) stalls every group: the core cannot forward such
// stores to the load (docs/performance.md, "Stop 20": 69-70 against 63-64 ns per particle-step).
// Only for units built with -mavx (kernel/double_avx.hpp).
#include "kernel/double_avx.hpp"
#include "kernel/pair_kinematics_lanes.hpp"

namespace rockdem::kernel {
namespace avx {

/// Four 3-vectors at p[0..3] (x, y, z contiguous) as x, y, z lanes.
inline void load_transposed(const double* const p[4], DoubleAvx& x, DoubleAvx& y, DoubleAvx& z) {
  const __m256d a = _mm256_set_m128d(_mm_loadu_pd(p[2]), _mm_loadu_pd(p[0]));  // x0 y0 x2 y2
  const __m256d b = _mm256_set_m128d(_mm_loadu_pd(p[3]), _mm_loadu_pd(p[1]));  // x1 y1 x3 y3
  x = DoubleAvx(_mm256_unpacklo_pd(a, b));
  y = DoubleAvx(_mm256_unpackhi_pd(a, b));
  z = DoubleAvx(_mm256_set_pd(p[3][2], p[2][2], p[1][2], p[0][2]));
}

/// The inverse of load_transposed.
inline void store_transposed(DoubleAvx x, DoubleAvx y, DoubleAvx z, double* const p[4]) {
  const __m256d a = _mm256_unpacklo_pd(x.v, y.v);  // x0 y0 x2 y2
  const __m256d b = _mm256_unpackhi_pd(x.v, y.v);  // x1 y1 x3 y3
  _mm_storeu_pd(p[0], _mm256_castpd256_pd128(a));
  _mm_storeu_pd(p[1], _mm256_castpd256_pd128(b));
  _mm_storeu_pd(p[2], _mm256_extractf128_pd(a, 1));
  _mm_storeu_pd(p[3], _mm256_extractf128_pd(b, 1));
  const __m128d z_lo = _mm256_castpd256_pd128(z.v), z_hi = _mm256_extractf128_pd(z.v, 1);
  _mm_store_sd(p[0] + 2, z_lo);
  _mm_storeh_pd(p[1] + 2, z_lo);
  _mm_store_sd(p[2] + 2, z_hi);
  _mm_storeh_pd(p[3] + 2, z_hi);
}

inline DoubleAvx load_scalars(const double* base, const long* index) {
  return DoubleAvx(_mm256_set_pd(base[index[3]], base[index[2]], base[index[1]], base[index[0]]));
}

/// Lane l = the 3-vector at base + 3 index[l] (std::vector<Vec3> storage seen as doubles).
inline LaneVec3<DoubleAvx8> gather3(const double* base, const long* index) {
  const double* p[8];
  for (int l = 0; l < 8; ++l) p[l] = base + 3 * index[l];
  LaneVec3<DoubleAvx8> v;
  load_transposed(p, v.x.lo, v.y.lo, v.z.lo);
  load_transposed(p + 4, v.x.hi, v.y.hi, v.z.hi);
  return v;
}

/// The 3-vector at base + 3 index[l] = lane l.
inline void scatter3(const LaneVec3<DoubleAvx8>& v, double* base, const long* index) {
  double* p[8];
  for (int l = 0; l < 8; ++l) p[l] = base + 3 * index[l];
  store_transposed(v.x.lo, v.y.lo, v.z.lo, p);
  store_transposed(v.x.hi, v.y.hi, v.z.hi, p + 4);
}

/// Lane l = base[index[l]].
inline DoubleAvx8 gather1(const double* base, const long* index) {
  return {load_scalars(base, index), load_scalars(base, index + 4)};
}

}  // namespace avx
}  // namespace rockdem::kernel
