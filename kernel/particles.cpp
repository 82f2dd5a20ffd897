#include "kernel/particles.hpp"

#include <numbers>

namespace rockdem::kernel {

void Particles::add(const Vec3& x, double r, double rho) {
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  position.push_back(x);
  velocity.push_back(Vec3::Zero());
  angular_velocity.push_back(Vec3::Zero());
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  total_rotation.push_back(Vec3::Zero());
  orientation.push_back(Eigen::Quaterniond::Identity());
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  fixed.push_back(0);
}

void Particles::reserve(std::size_t n) {
  for (auto* v : {&position, &velocity, &angular_velocity, &force, &torque, &total_rotation})
    v->reserve(n);
  orientation.reserve(n);
  radius.reserve(n);
  mass.reserve(n);
  inertia.reserve(n);
  fixed.reserve(n);
}

double Particles::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < size(); ++i) e += kinetic_energy(i);
  return e;
}

}  // namespace rockdem::kernel
