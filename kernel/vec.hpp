#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rockdem::kernel {
using Vec3 = Eigen::Vector3d;
}  // namespace rockdem::kernel
