#include <cmath>

#include "calibrate/packing.hpp"

namespace rockdem::calibrate {

Packing generate_simple_cubic(const Container& c, double r, Container* fitted) {
  const double a = 2.0 * r;  // lattice spacing: neighbours just touch
  const bool round = c.shape == Shape::kCylinder || c.shape == Shape::kDisc;
  const double wx = round ? c.diameter : c.width;
  const double wy = round ? c.diameter : (c.shape == Shape::kPrism ? c.width : c.thickness);
  const int nx = std::max(1, static_cast<int>(std::floor(wx / a + 1e-9)));
  const int ny = std::max(1, static_cast<int>(std::floor(wy / a + 1e-9)));
  const int nz = std::max(1, static_cast<int>(std::floor(c.height / a + 1e-9)));
  Packing p;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 x((i + 0.5) * a - 0.5 * nx * a, (j + 0.5) * a - 0.5 * ny * a, (k + 0.5) * a);
        if (round && std::hypot(x[0], x[1]) > 0.5 * c.diameter - r) continue;
        p.position.push_back(x);
        p.radius.push_back(r);
      }
  if (fitted) {
    *fitted = c;
    fitted->height = nz * a;
    if (round) {
      fitted->diameter = std::min(nx, ny) * a;
    } else {
      fitted->width = nx * a;
      fitted->thickness = ny * a;
    }
  }
  return p;
}

}  // namespace rockdem::calibrate
