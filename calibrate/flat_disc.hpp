#pragma once
// The tensile stress at the centre of a flattened Brazilian disc. Loaded on two flats that
// each subtend 2 alpha, the disc's centre carries sigma_t = k(alpha) 2 F / (pi D t), with
// (Wang, Jia, Kou, Zhang & Lindqvist 2004, "The flattened Brazilian disc specimen used for
// testing elastic modulus, tensile strength and fracture toughness of brittle rocks",
// Int. J. Rock Mech. Min. Sci. 41, 245-253)
//   k = (2 cos^3 alpha + cos alpha + sin alpha / alpha)^2 / (8 (cos alpha + sin alpha / alpha))
//       x alpha / sin alpha.
// k -> 1 as the flats vanish (the point-load formula); for 2 alpha = 20 degrees k = 0.960, so
// the point-load formula reads 4.1 % high there.
#include <cmath>

namespace rockdem::calibrate {

/// k(alpha) for flats that each subtend `flat_angle` = 2 alpha [rad], in [0, pi/3]; 1 at 0.
inline double flat_disc_factor(double flat_angle) {
  const double a = 0.5 * flat_angle;
  if (a <= 0.0) return 1.0;
  const double c = std::cos(a), sinc = std::sin(a) / a;
  const double top = 2.0 * c * c * c + c + sinc;
  return top * top / (8.0 * (c + sinc)) / sinc;
}

/// A disc splits from its centre when its failure starts in the middle of the loaded diameter:
/// at least the share of the pre-peak breaks within R/2 of the axis that a uniform spread over
/// the disc puts there (0.25). A disc crushing under its flats puts almost none there.
inline constexpr double kCentreSplitShare = 0.25;

}  // namespace rockdem::calibrate
