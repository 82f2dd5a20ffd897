#pragma once
// Rigid spheres stored as structure-of-arrays: one contiguous array per attribute, so the
// integrator and the force gathers stream through memory (Cabana-style slices).
#include <cstddef>
#include <vector>

#include "kernel/vec.hpp"

namespace rockdem::kernel {

struct Particles {
  std::vector<Vec3> position;                   ///< centre [m]
  std::vector<Vec3> velocity;                   ///< translational velocity at t - dt/2 [m/s]
  std::vector<Vec3> angular_velocity;           ///< angular velocity at t - dt/2 [rad/s]
  std::vector<Vec3> force;                      ///< resultant force at t [N]
  std::vector<Vec3> torque;                     ///< resultant moment about the centre at t [N m]
  std::vector<Vec3> total_rotation;             ///< accumulated rotation vector sum of dtheta [rad]
  std::vector<Eigen::Quaterniond> orientation;  ///< exact orientation (if tracked)
  std::vector<double> radius;                   ///< [m]
  std::vector<double> mass;                     ///< [kg]
  std::vector<double> inertia;                  ///< moment of inertia 2/5 m r^2 [kg m^2]
  std::vector<unsigned char> fixed;             ///< 1: never integrated (held in place)

  std::size_t size() const { return radius.size(); }
  /// Appends a sphere of radius r [m] and density rho [kg/m^3] at rest.
  void add(const Vec3& x, double r, double rho);
  void reserve(std::size_t n);
  /// Sum of 1/2 m v^2 + 1/2 J w^2 [J] with the stored (half-step) velocities.
  double kinetic_energy() const;
  /// The same for sphere i alone [J].
  double kinetic_energy(std::size_t i) const {
    return 0.5 * mass[i] * velocity[i].squaredNorm() +
           0.5 * inertia[i] * angular_velocity[i].squaredNorm();
  }
};

}  // namespace rockdem::kernel
