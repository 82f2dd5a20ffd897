// Built with -mavx (CMakeLists.txt) and without FMA; called only where the CPU has AVX.
// Everything instantiated here is on types in an anonymous namespace, so no inline function
// compiled for AVX can be picked by the linker for the rest of the program, which must run on
// any x86-64.
#include "kernel/bond_lanes_avx.hpp"

#if defined(__x86_64__) && defined(__AVX__)
#include <immintrin.h>

#include "kernel/law_bond_brittle_lanes.hpp"

namespace rockdem::kernel {
namespace {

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

DoubleAvx operator+(DoubleAvx a, DoubleAvx b) { return DoubleAvx(_mm256_add_pd(a.v, b.v)); }
DoubleAvx operator-(DoubleAvx a, DoubleAvx b) { return DoubleAvx(_mm256_sub_pd(a.v, b.v)); }
DoubleAvx operator*(DoubleAvx a, DoubleAvx b) { return DoubleAvx(_mm256_mul_pd(a.v, b.v)); }
DoubleAvx operator/(DoubleAvx a, DoubleAvx b) { return DoubleAvx(_mm256_div_pd(a.v, b.v)); }
DoubleAvx sqrt(DoubleAvx a) { return DoubleAvx(_mm256_sqrt_pd(a.v)); }
// Ordered, non-signalling: false for NaN, as the scalar comparisons and SSE2's cmpgt/cmplt.
MaskAvx operator>(DoubleAvx a, DoubleAvx b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
MaskAvx operator<(DoubleAvx a, DoubleAvx b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
DoubleAvx select(MaskAvx m, DoubleAvx a, DoubleAvx b) {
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
DoubleAvx8 operator+(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo + b.lo, a.hi + b.hi}; }
DoubleAvx8 operator-(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo - b.lo, a.hi - b.hi}; }
DoubleAvx8 operator*(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo * b.lo, a.hi * b.hi}; }
DoubleAvx8 operator/(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo / b.lo, a.hi / b.hi}; }
DoubleAvx8 sqrt(DoubleAvx8 a) { return {sqrt(a.lo), sqrt(a.hi)}; }
MaskAvx8 operator>(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo > b.lo, a.hi > b.hi}; }
MaskAvx8 operator<(DoubleAvx8 a, DoubleAvx8 b) { return {a.lo < b.lo, a.hi < b.hi}; }
DoubleAvx8 select(MaskAvx8 m, DoubleAvx8 a, DoubleAvx8 b) {
  return {select(m.lo, a.lo, b.lo), select(m.hi, a.hi, b.hi)};
}

using Lane = DoubleAvx8;
constexpr int L = Lane::kLanes;
static_assert(L == kAvxBondLanes);

// Lane l = the 3-vector at base + 3 index[l].
LaneVec3<Lane> gather3(const double* base, const long* index) {
  double c[3][L];
  for (int l = 0; l < L; ++l)
    for (int d = 0; d < 3; ++d) c[d][l] = base[3 * index[l] + d];
  return {Lane::gather(c[0]), Lane::gather(c[1]), Lane::gather(c[2])};
}

void scatter3(const LaneVec3<Lane>& v, double* base, const long* index) {
  double c[3][L];
  v.x.scatter(c[0]);
  v.y.scatter(c[1]);
  v.z.scatter(c[2]);
  for (int l = 0; l < L; ++l)
    for (int d = 0; d < 3; ++d) base[3 * index[l] + d] = c[d][l];
}

}  // namespace

bool avx_bond_lanes_available() { return __builtin_cpu_supports("avx"); }

void compute_bond_group_avx(const BondBrittleParams& params, const BondArraysView& view,
                            const long* bonds, double dt) {
  long i[L], j[L];
  double ri[L], rj[L], rest[L], mass[L];
  for (int l = 0; l < L; ++l) {
    i[l] = view.i[bonds[l]], j[l] = view.j[bonds[l]];
    ri[l] = view.radius[i[l]], rj[l] = view.radius[j[l]];
    rest[l] = view.rest[bonds[l]], mass[l] = view.reduced_mass[bonds[l]];
  }
  const BondLanesInput<Lane> in{gather3(view.position, i), gather3(view.position, j),
                                gather3(view.velocity, i), gather3(view.velocity, j),
                                gather3(view.spin, i),     gather3(view.spin, j),
                                Lane::gather(ri),          Lane::gather(rj),
                                Lane::gather(rest),        Lane::gather(mass)};
  LaneVec3<Lane> u = gather3(view.shear, bonds);
  const auto r = bond_brittle_force_lanes(params, in, u, dt);
  scatter3(u, view.shear, bonds);
  scatter3(r.force_on_i, view.force, bonds);
  scatter3(r.torque_i, view.torque_i, bonds);
  scatter3(r.torque_j, view.torque_j, bonds);
  for (int l = 0; l < L; ++l) view.failure[bonds[l]] = static_cast<unsigned char>(r.failure[l]);
}

}  // namespace rockdem::kernel

#else  // no AVX unit in this build (not x86-64, or built without -mavx)
#include <stdexcept>

namespace rockdem::kernel {
bool avx_bond_lanes_available() { return false; }
void compute_bond_group_avx(const BondBrittleParams&, const BondArraysView&, const long*, double) {
  throw std::logic_error("compute_bond_group_avx called in a build without the AVX unit");
}
}  // namespace rockdem::kernel
#endif
