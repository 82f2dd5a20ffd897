// Built with -mavx (CMakeLists.txt) and without FMA; called only where the CPU has AVX.
// Everything instantiated here is on the AVX lane types (kernel/double_avx.hpp), which exist
// only in AVX units, so no function compiled for AVX can be picked by the linker for the rest
// of the program, which must run on any x86-64.
#include "kernel/bond_lanes_avx.hpp"

#if defined(__x86_64__) && defined(__AVX__)
#include "kernel/lanes_avx.hpp"
#include "kernel/law_bond_brittle_lanes.hpp"

namespace rockdem::kernel {
namespace {

using Lane = avx::DoubleAvx8;
constexpr int L = Lane::kLanes;
static_assert(L == kAvxBondLanes);

}  // namespace

bool avx_bond_lanes_available() { return __builtin_cpu_supports("avx"); }

void compute_bond_group_avx(const BondBrittleParams& params, const BondArraysView& view,
                            const long* bonds, double dt) {
  using avx::gather1, avx::gather3, avx::scatter3;
  long i[L], j[L];
  for (int l = 0; l < L; ++l) i[l] = view.i[bonds[l]], j[l] = view.j[bonds[l]];
  const BondLanesInput<Lane> in{gather3(view.position, i), gather3(view.position, j),
                                gather3(view.velocity, i), gather3(view.velocity, j),
                                gather3(view.spin, i),     gather3(view.spin, j),
                                gather1(view.radius, i),   gather1(view.radius, j),
                                gather1(view.rest, bonds), gather1(view.reduced_mass, bonds)};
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
