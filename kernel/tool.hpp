#pragma once
// A rigid tool (pick, disc cutter) made of triangular facets, moving with prescribed rigid-body
// kinematics: its pivot translates at `velocity` and the body turns about `axis` through the
// pivot at `angular_speed`. That covers a linear cutting test (no rotation), a pick on a
// rotating drum (pivot at the drum centre) and a rolling disc (pivot at the disc centre,
// angular_speed tied to the travel, or integrated from the contact moment when free_rolling).
// Spheres touch it through the frictional contact law, without cohesion.
#include <vector>

#include "kernel/sphere_mesh_contact.hpp"
#include "kernel/tool_mesh.hpp"

namespace rockdem::kernel {

struct Tool {
  TriangleMesh mesh;                ///< surface at the start (world frame) [m]
  Vec3 pivot_start = Vec3::Zero();  ///< the pivot where the mesh is given [m]
  Vec3 pivot = Vec3::Zero();        ///< the pivot now [m]
  Vec3 axis = Vec3::UnitY();        ///< unit rotation axis [-]
  double angle = 0.0;               ///< rotation since the start about axis [rad]
  Vec3 velocity = Vec3::Zero();     ///< of the pivot [m/s]
  double angular_speed = 0.0;       ///< about axis [rad/s]
  double stiffness = 0.0;           ///< sphere-tool normal contact stiffness [N/m]
  double shear_stiffness = 0.0;     ///< sphere-tool tangential contact stiffness [N/m]
  double friction = 0.0;            ///< sphere-tool Coulomb coefficient [-]
  /// Free rolling: angular_speed follows the moment of the contact forces about the axis,
  /// dOmega/dt = (M_axis - sign(Omega) bearing_moment) / rolling_inertia. Otherwise prescribed.
  bool free_rolling = false;
  double rolling_inertia = 0.0;  ///< moment of inertia about the axis [kg m^2]
  double bearing_moment = 0.0;   ///< resisting moment of the bearing [N m]
  /// A sphere deeper in the tool than this fraction of its radius stops the run: past it the
  /// linear contact no longer represents the pair (the centre nears the surface and the closest
  /// facet can flip the normal, pushing the sphere out through the tool) [-], (0, 1].
  double overlap_limit = 0.5;

  Vec3 reaction = Vec3::Zero();  ///< force the spheres exert on the tool, last step [N]
  Vec3 moment = Vec3::Zero();    ///< their moment about the pivot, last step [N m]
  double work = 0.0;             ///< work done by the tool on the spheres since the start [J]
  int touching = 0;              ///< spheres in contact, last step
  /// Deepest sphere overlap since the start, as a fraction of that sphere's radius [-].
  double deepest_overlap = 0.0;

  // Kept by the simulation: vertices where they are now, spheres within reach at the last
  // neighbour build with the facets near each (compressed rows) and their shear history.
  std::vector<Vec3> vertices;
  std::vector<int> candidates;
  std::vector<int> facet_start, facet_list;
  std::vector<Vec3> shear;
  // Rebuild test: facets far from every sphere may move farther before one can touch them.
  // Each vertex's allowance is the gap of its nearest facet to the spheres' bounding box less
  // the largest radius, or the skin if that is smaller: rigid motion moves a facet's points
  // at most as far as its farthest vertex, so max over vertices of (travel - allowance) plus
  // the spheres' own largest travel > 0 is exactly when the lists may miss a contact.
  std::vector<Vec3> vertices_at_rebuild;
  std::vector<double> vertex_allowance;
  double reach = 0.0;  ///< largest distance of a vertex from the pivot [m]

  /// Rotation since the start.
  Eigen::Matrix3d rotation() const { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }
  /// Velocity of the tool's material point at x [m/s].
  Vec3 velocity_at(const Vec3& x) const { return velocity + angular_speed * axis.cross(x - pivot); }
  /// Contact of candidate c (a sphere of `candidates` at `centre`, radius [m]) with the facets
  /// listed for it at the last neighbour build.
  SphereMeshContact candidate_contact(std::size_t c, const Vec3& centre, double radius) const {
    const std::span<const int> near(facet_list.data() + facet_start[c],
                                    facet_list.data() + facet_start[c + 1]);
    return sphere_mesh_contact(centre, radius, vertices, mesh.facets, near);
  }
  /// Puts the vertices where the pose says.
  void place_vertices();
  /// Sets `reach` from the vertices and the pivot (a rigid body's is constant; call it after
  /// changing the mesh or the pivot it is measured from).
  void measure_reach();
};

}  // namespace rockdem::kernel
