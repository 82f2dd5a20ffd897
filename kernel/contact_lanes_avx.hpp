#pragma once
// The contact lane law (law_contact_pair_lanes.hpp) on eight contacts in two AVX registers,
// compiled in its own unit (kernel/contact_lanes_avx.cpp, -mavx, no FMA) and chosen at run time
// where the CPU has AVX, as the bonds' AVX group is (kernel/bond_lanes_avx.hpp): each lane still
// gives the scalar function's bits (ContactLaw.AvxGroupMatchesScalarBitForBit).
#include "kernel/law_contact_pair.hpp"

namespace rockdem::kernel {

/// The arrays a group of contacts reads and writes, as raw doubles: 3-vectors are x, y, z
/// contiguous per item (std::vector<Vec3> storage), scalars one per item.
struct ContactArraysView {
  const double* position;  ///< per particle, 3 each [m]
  const double* velocity;  ///< per particle, 3 each [m/s]
  const double* spin;      ///< per particle, 3 each [rad/s]
  const double* radius;    ///< per particle [m]
  const double* mass;      ///< per particle [kg]
  const int* i;            ///< per contact: first particle
  const int* j;            ///< per contact: second particle
  const double* reach;     ///< per contact [m]
  double* shear;           ///< per contact, 3 each: u_T, read and updated [m]
  double* rolling;         ///< per contact, 3 each: rolling moment, read and updated [N m]
  double* force;           ///< per contact, 3 each: force on i [N]
  double* torque_i;        ///< per contact, 3 each [N m]
  double* torque_j;        ///< per contact, 3 each [N m]
  double* work;            ///< per contact: dissipated this step [J]
};

/// Contacts per call of compute_contact_group_avx.
inline constexpr int kAvxContactLanes = 8;

/// True where the build has the AVX unit and this CPU executes AVX.
bool avx_contact_lanes_available();

/// contact_pair_force on the kAvxContactLanes contacts contacts[0..7], writing their outputs
/// and histories into the view's arrays. Call only where avx_contact_lanes_available().
void compute_contact_group_avx(const FrictionalParams& law, const RollingParams& rolling,
                               const ContactArraysView& view, const long* contacts, double dt);

}  // namespace rockdem::kernel
