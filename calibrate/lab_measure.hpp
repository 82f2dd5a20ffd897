#pragma once
// Measurements of a virtual test: strains from particle displacements (like gauges glued to a
// real specimen, so platen bedding does not enter E), and least-squares fits.
#include <span>
#include <vector>

#include "kernel/particles.hpp"

namespace rockdem::calibrate {

using kernel::Vec3;

/// Slope of the least-squares line y = a + b x through the points [dy/dx].
double least_squares_slope(std::span<const double> x, std::span<const double> y);

/// Particles of the central part of a specimen whose displacement field is fitted by a
/// homogeneous strain: axial strain along `axis` from u_axis against position, lateral strain
/// from the radial displacement about the axis through the section's centre.
class StrainGauge {
 public:
  /// Uses particles whose coordinate along axis lies in [lo, hi] [m].
  StrainGauge(const kernel::Particles& p, int axis, double lo, double hi);
  /// Compressive axial strain, positive when shortening [-].
  double axial_strain(const kernel::Particles& p) const;
  /// Lateral strain, positive when expanding [-].
  double lateral_strain(const kernel::Particles& p) const;
  std::size_t size() const { return index_.size(); }

 private:
  int axis_;
  std::vector<int> index_;
  std::vector<Vec3> reference_;
  double centre_;
  Vec3 section_centre_;
};

/// Indices of samples [first, last) on the rising branch before the peak whose stress lies in
/// [low, high] x peak. Returns an empty range if there are fewer than 3.
std::pair<std::size_t, std::size_t> fit_window(std::span<const double> stress, std::size_t peak,
                                               double low, double high);

}  // namespace rockdem::calibrate
