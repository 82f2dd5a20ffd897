#pragma once
// Moving 3-vectors and scalars of eight items between memory and the AVX lane types by register
// shuffles. The generic gather3/scatter3 (law_bond_brittle_lanes.hpp) go through a stack array
// written one way and read the other, which the core cannot forward from store to load: it
// stalls on every group. Only for units built with -mavx (kernel/double_avx.hpp).
#include "kernel/double_avx.hpp"
#include "kernel/law_bond_brittle_lanes.hpp"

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

inline void store_scalars(DoubleAvx v, double* base, const long* index) {
  const __m128d lo = _mm256_castpd256_pd128(v.v), hi = _mm256_extractf128_pd(v.v, 1);
  _mm_store_sd(base + index[0], lo);
  _mm_storeh_pd(base + index[1], lo);
  _mm_store_sd(base + index[2], hi);
  _mm_storeh_pd(base + index[3], hi);
}

}  // namespace avx

template <>
inline LaneVec3<avx::DoubleAvx8> gather3<avx::DoubleAvx8>(const double* base, const long* index) {
  const double* p[8];
  for (int l = 0; l < 8; ++l) p[l] = base + 3 * index[l];
  LaneVec3<avx::DoubleAvx8> v;
  avx::load_transposed(p, v.x.lo, v.y.lo, v.z.lo);
  avx::load_transposed(p + 4, v.x.hi, v.y.hi, v.z.hi);
  return v;
}

template <>
inline void scatter3<avx::DoubleAvx8>(const LaneVec3<avx::DoubleAvx8>& v, double* base,
                                      const long* index) {
  double* p[8];
  for (int l = 0; l < 8; ++l) p[l] = base + 3 * index[l];
  avx::store_transposed(v.x.lo, v.y.lo, v.z.lo, p);
  avx::store_transposed(v.x.hi, v.y.hi, v.z.hi, p + 4);
}

template <>
inline avx::DoubleAvx8 gather1<avx::DoubleAvx8>(const double* base, const long* index) {
  return {avx::load_scalars(base, index), avx::load_scalars(base, index + 4)};
}

template <>
inline void scatter1<avx::DoubleAvx8>(avx::DoubleAvx8 v, double* base, const long* index) {
  avx::store_scalars(v.lo, base, index);
  avx::store_scalars(v.hi, base, index + 4);
}

}  // namespace rockdem::kernel
