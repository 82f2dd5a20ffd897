#pragma once
// The lane law (law_bond_brittle_lanes.hpp) on eight bonds in two AVX registers instead of four
// in two SSE2 registers, compiled in its own unit (kernel/bond_lanes_avx.cpp, built with -mavx) and
// chosen at run time where the CPU has AVX. Packed AVX add, multiply, divide and square root are
// the same correctly rounded IEEE operations as SSE2's and the unit is built without FMA, so each
// lane still gives the scalar law's bits: the grouping and the instruction set change no
// result (tests/test_bond_lanes.cpp, BondLaw.AvxLanesMatchScalarBitForBit).
// Why: the bond pass is a chain of dependent square roots and divisions; one 256-bit register
// does four lanes of them per instruction where SSE2 does two (docs/performance.md, "Stop 20").
#include "kernel/law_bond_brittle.hpp"

namespace rockdem::kernel {

/// The arrays a group of bonds reads and writes, as raw doubles: 3-vectors are x, y, z
/// contiguous per item (std::vector<Vec3> storage), scalars one per item.
struct BondArraysView {
  const double* position;      ///< per particle, 3 each [m]
  const double* velocity;      ///< per particle, 3 each [m/s]
  const double* spin;          ///< per particle, 3 each [rad/s]
  const double* radius;        ///< per particle [m]
  const int* i;                ///< per bond: first particle
  const int* j;                ///< per bond: second particle
  const double* rest;          ///< per bond: rest length [m]
  const double* reduced_mass;  ///< per bond [kg]
  double* shear;               ///< per bond, 3 each: u_T, read and updated [m]
  double* force;               ///< per bond, 3 each: force on i [N]
  double* torque_i;            ///< per bond, 3 each [N m]
  double* torque_j;            ///< per bond, 3 each [N m]
  unsigned char* failure;      ///< per bond: BondFailure of this step
};

/// Bonds per call of compute_bond_group_avx.
inline constexpr int kAvxBondLanes = 8;

/// True where the build has the AVX unit and this CPU executes AVX.
bool avx_bond_lanes_available();

/// bond_brittle_force on the kAvxBondLanes bonds bonds[0..7] (all intact), writing their
/// force, torques, updated shear and failure into the view's arrays. Call only where
/// avx_bond_lanes_available().
void compute_bond_group_avx(const BondBrittleParams& params, const BondArraysView& view,
                            const long* bonds, double dt);

}  // namespace rockdem::kernel
