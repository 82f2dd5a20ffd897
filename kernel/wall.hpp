#pragma once
// Rigid planar wall (platen) moving with a prescribed velocity. Spheres touch it through the
// frictional contact law; the wall never bonds.
#include <vector>

#include "kernel/vec.hpp"

namespace rockdem::kernel {

struct Wall {
  Vec3 point = Vec3::Zero();         ///< a point on the plane [m]
  Vec3 normal = Vec3::UnitZ();       ///< unit normal pointing to the side the spheres are on
  Vec3 velocity = Vec3::Zero();      ///< prescribed velocity [m/s]
  double stiffness = 0.0;            ///< normal contact stiffness [N/m]
  double shear_stiffness = 0.0;      ///< tangential contact stiffness [N/m]
  double friction = 0.0;             ///< Coulomb coefficient sphere-wall [-]
  Vec3 reaction = Vec3::Zero();      ///< force the spheres exert on the wall, last step [N]
  Vec3 displacement = Vec3::Zero();  ///< total displacement since the start [m]

  // Owned by the neighbour search: spheres within reach of the plane, with shear history.
  std::vector<int> candidates;
  std::vector<Vec3> shear;
  Vec3 moved_since_rebuild = Vec3::Zero();

  /// Signed distance of a point from the plane, positive on the spheres' side [m].
  double distance(const Vec3& x) const { return (x - point).dot(normal); }
};

}  // namespace rockdem::kernel
