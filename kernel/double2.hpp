#pragma once
// Two doubles in one SSE2 register, for evaluating a pair law on two pairs at once. Every
// operation is the packed form of the scalar IEEE one (add, sub, mul, div, sqrt: correctly
// rounded per lane) and the build has no FMA contraction (baseline x86-64), so each lane
// gives the same bits as the scalar code doing the same operations in the same order. A build
// for a CPU with FMA (-march=native) may contract the two differently: the test
// BondLaw.LanesMatchScalarBitForBit says so if it does.
// Why: the bond law is one long chain of dependent square roots and divisions; one bond at a
// time leaves the core waiting on their latency (docs/performance.md, "Stop 17").
#include <emmintrin.h>

namespace rockdem::kernel {

struct Double2 {
  static constexpr int kLanes = 2;
  __m128d v;

  Double2() = default;
  explicit Double2(__m128d x) : v(x) {}
  /// Both lanes the same value.
  explicit Double2(double x) : v(_mm_set1_pd(x)) {}
  /// Lane l = v[l].
  static Double2 gather(const double* v) { return Double2(_mm_loadu_pd(v)); }
  void scatter(double* out) const { _mm_storeu_pd(out, v); }
};

inline Double2 operator+(Double2 a, Double2 b) { return Double2(_mm_add_pd(a.v, b.v)); }
inline Double2 operator-(Double2 a, Double2 b) { return Double2(_mm_sub_pd(a.v, b.v)); }
inline Double2 operator*(Double2 a, Double2 b) { return Double2(_mm_mul_pd(a.v, b.v)); }
inline Double2 operator/(Double2 a, Double2 b) { return Double2(_mm_div_pd(a.v, b.v)); }
inline Double2 sqrt(Double2 a) { return Double2(_mm_sqrt_pd(a.v)); }

/// All bits set in a lane where the comparison holds (false for NaN, as in scalar code).
struct Mask2 {
  __m128d v;
  /// Bit 0: lane 0 holds, bit 1: lane 1 holds.
  int bits() const { return _mm_movemask_pd(v); }
};
inline Mask2 operator>(Double2 a, Double2 b) { return {_mm_cmpgt_pd(a.v, b.v)}; }
inline Mask2 operator<(Double2 a, Double2 b) { return {_mm_cmplt_pd(a.v, b.v)}; }
/// Lane by lane: m ? a : b.
inline Double2 select(Mask2 m, Double2 a, Double2 b) {
  return Double2(_mm_or_pd(_mm_and_pd(m.v, a.v), _mm_andnot_pd(m.v, b.v)));
}

/// Four doubles as two SSE2 registers: the same per-lane arithmetic as Double2, with two
/// independent dependency chains interleaved instruction by instruction for the core to
/// overlap.
struct Double4 {
  static constexpr int kLanes = 4;
  Double2 lo, hi;

  Double4() = default;
  Double4(Double2 a, Double2 b) : lo(a), hi(b) {}
  explicit Double4(double x) : lo(x), hi(x) {}
  static Double4 gather(const double* v) { return {Double2::gather(v), Double2::gather(v + 2)}; }
  void scatter(double* out) const {
    lo.scatter(out);
    hi.scatter(out + 2);
  }
};
struct Mask4 {
  Mask2 lo, hi;
  int bits() const { return lo.bits() | hi.bits() << 2; }
};
inline Double4 operator+(Double4 a, Double4 b) { return {a.lo + b.lo, a.hi + b.hi}; }
inline Double4 operator-(Double4 a, Double4 b) { return {a.lo - b.lo, a.hi - b.hi}; }
inline Double4 operator*(Double4 a, Double4 b) { return {a.lo * b.lo, a.hi * b.hi}; }
inline Double4 operator/(Double4 a, Double4 b) { return {a.lo / b.lo, a.hi / b.hi}; }
inline Double4 sqrt(Double4 a) { return {sqrt(a.lo), sqrt(a.hi)}; }
inline Mask4 operator>(Double4 a, Double4 b) { return {a.lo > b.lo, a.hi > b.hi}; }
inline Mask4 operator<(Double4 a, Double4 b) { return {a.lo < b.lo, a.hi < b.hi}; }
inline Double4 select(Mask4 m, Double4 a, Double4 b) {
  return {select(m.lo, a.lo, b.lo), select(m.hi, a.hi, b.hi)};
}

}  // namespace rockdem::kernel
