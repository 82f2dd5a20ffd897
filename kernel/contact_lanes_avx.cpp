// Built with -mavx (CMakeLists.txt) and without FMA; called only where the CPU has AVX. As in
// kernel/bond_lanes_avx.cpp, everything instantiated here is on the AVX lane types, which
// exist only in AVX units, so the linker cannot pick an AVX function for the rest of the
// program.
#include "kernel/contact_lanes_avx.hpp"

#if defined(__x86_64__) && defined(__AVX__)
#include "kernel/lanes_avx.hpp"
#include "kernel/law_contact_pair_lanes.hpp"

namespace rockdem::kernel {
namespace {

using Lane = avx::DoubleAvx8;
constexpr int L = Lane::kLanes;
static_assert(L == kAvxContactLanes);

void scatter1(Lane v, double* base, const long* index) {
  double lanes[L];
  v.scatter(lanes);
  for (int l = 0; l < L; ++l) base[index[l]] = lanes[l];
}

}  // namespace

bool avx_contact_lanes_available() { return __builtin_cpu_supports("avx"); }

void compute_contact_group_avx(const FrictionalParams& law, const RollingParams& rolling,
                               const ContactArraysView& view, const long* contacts, double dt) {
  using avx::gather1, avx::gather3, avx::scatter3;
  long i[L], j[L];
  for (int l = 0; l < L; ++l) i[l] = view.i[contacts[l]], j[l] = view.j[contacts[l]];
  const ContactLanesInput<Lane> in{
      gather3(view.position, i), gather3(view.position, j),    gather3(view.velocity, i),
      gather3(view.velocity, j), gather3(view.spin, i),        gather3(view.spin, j),
      gather1(view.radius, i),   gather1(view.radius, j),      gather1(view.mass, i),
      gather1(view.mass, j),     gather1(view.reach, contacts)};
  LaneVec3<Lane> shear = gather3(view.shear, contacts);
  LaneVec3<Lane> moment = rolling.coefficient > 0.0
                              ? gather3(view.rolling, contacts)
                              : LaneVec3<Lane>{Lane(0.0), Lane(0.0), Lane(0.0)};
  const auto r = contact_pair_force_lanes(law, rolling, in, shear, moment, dt);
  scatter3(shear, view.shear, contacts);
  if (rolling.coefficient > 0.0) scatter3(moment, view.rolling, contacts);
  scatter3(r.force_on_i, view.force, contacts);
  scatter3(r.torque_i, view.torque_i, contacts);
  scatter3(r.torque_j, view.torque_j, contacts);
  scatter1(r.work, view.work, contacts);
}

}  // namespace rockdem::kernel

#else  // no AVX unit in this build (not x86-64, or built without -mavx)
#include <stdexcept>

namespace rockdem::kernel {
bool avx_contact_lanes_available() { return false; }
void compute_contact_group_avx(const FrictionalParams&, const RollingParams&,
                               const ContactArraysView&, const long*, double) {
  throw std::logic_error("compute_contact_group_avx called in a build without the AVX unit");
}
}  // namespace rockdem::kernel
#endif
