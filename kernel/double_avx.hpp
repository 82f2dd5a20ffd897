#pragma once
// Four doubles in one AVX register (DoubleAvx) and eight in two (DoubleAvx8), with the same
// interface as Double2 and Double4 (kernel/double2.hpp): the lane laws run on them unchanged.
// Each operation is the packed form of the scalar IEEE one, so each lane gives the scalar
// code's bits. Include only in units built with -mavx (and without FMA), whose entry points
// are called after a run-time check: these types exist nowhere else, so no function compiled
// for AVX is shared with the rest of the program.
#ifndef __AVX__
#error "kernel/double_avx.hpp needs a unit built with -mavx"
#endif
#include <immintrin.h>

namespace rockdem::kernel::avx {

struct MaskAvx {
  __m256d v;
  int bits() const { return _mm256_movemask_pd(v); }
};

struct DoubleAvx {
  static constexpr int kLanes = 4;
  __m256d v;

  DoubleAvx() = default;
  explicit DoubleAvx(__m256d x) : v(x) {}
  explicit DoubleAvx(double x) : v(_mm256_set1_pd(x)) {}
  static DoubleAvx gather(const double* x) { return DoubleAvx(_mm256_loadu_pd(x)); }
  void scatter(double* out) const { _mm256_storeu_pd(out, v); }
};

inline DoubleAvx operator+(DoubleAvx a, DoubleAvx b) { return DoubleAvx(_mm256_add_pd(a.v, b.v)); }
inline DoubleAvx operator-(DoubleAvx a, DoubleAvx b) { return DoubleAvx(_mm256_sub_pd(a.v, b.v)); }
inline DoubleAvx operator*(DoubleAvx a, DoubleAvx b) { return DoubleAvx(_mm256_mul_pd(a.v, b.v)); }
inline DoubleAvx operator/(DoubleAvx a, DoubleAvx b) { return DoubleAvx(_mm256_div_pd(a.v, b.v)); }
inline DoubleAvx sqrt(DoubleAvx a) { return DoubleAvx(_mm256_sqrt_pd(a.v)); }
/// |a|: the sign bit cleared, as std::abs does.
inline DoubleAvx abs(DoubleAvx a) { return DoubleAvx(_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)); }
// Ordered, non-signalling: false for NaN, as the scalar comparisons and SSE2's cmpgt/cmplt.
inline MaskAvx operator>(DoubleAvx a, DoubleAvx b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
inline MaskAvx operator<(DoubleAvx a, DoubleAvx b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
inline DoubleAvx select(MaskAvx m, DoubleAvx a, DoubleAvx b) {
  return DoubleAvx(_mm256_blendv_pd(b.v, a.v, m.v));
}

// Eight lanes as two AVX registers: two independent dependency chains for the core to overlap,
// as Double4 does with two SSE2 registers.
struct MaskAvx8 {
  MaskAvx lo, hi;
  int bits() const { return lo.bits() | hi.bits() << 4; }
};
struct DoubleAvx8 {
  static constexpr int kLanes = 8;
  DoubleAvx lo, hi;

  DoubleAvx8() = default;
  DoubleAvx8(DoubleAvx a, DoubleAvx b) : lo(a), hi(b) {}
  explicit DoubleAvx8(double x) : lo(x), hi(x) {}
  static DoubleAvx8 gather(const double* x) {
    return {DoubleAvx::gather(x), DoubleAvx::gather(x + 4)};
  }
  void scatter(double* out) const {
    lo.scatter(out);
    hi.scatter(out + 4);
  }
};
inline DoubleAvx8 operator+(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo + b.lo, a.hi + b.hi}; }
inline DoubleAvx8 operator-(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo - b.lo, a.hi - b.hi}; }
inline DoubleAvx8 operator*(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo * b.lo, a.hi * b.hi}; }
inline DoubleAvx8 operator/(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo / b.lo, a.hi / b.hi}; }
inline DoubleAvx8 sqrt(DoubleAvx8 a) { return {sqrt(a.lo), sqrt(a.hi)}; }
inline DoubleAvx8 abs(DoubleAvx8 a) { return {abs(a.lo), abs(a.hi)}; }
inline MaskAvx8 operator>(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo > b.lo, a.hi > b.hi}; }
inline MaskAvx8 operator<(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo < b.lo, a.hi < b.hi}; }
inline DoubleAvx8 select(MaskAvx8 m, DoubleAvx8 a, DoubleAvx8 b) {
  return {select(m.lo, a.lo, b.lo), select(m.hi, a.hi, b.hi)};
}

}  // namespace rockdem::kernel::avx
