#pragma once
// Hoek-Brown's criterion for intact rock, sigma_1 = sigma_3 + sigma_c sqrt(m sigma_3 / sigma_c
// + 1) (Hoek & Brown 1980; the intact form, s = 1, a = 0.5). A triaxial target may be given as
// m instead of sigma_1, and reports give the m a confined strength implies.
#include <cmath>

namespace rockdem::calibrate {

/// The peak axial stress [Pa] at confining stress sigma_3 [Pa] of a rock with uniaxial
/// strength sigma_c [Pa] and Hoek-Brown constant m [-].
inline double hoek_brown_sigma_1(double sigma_c, double sigma_3, double m) {
  return sigma_3 + sigma_c * std::sqrt(m * sigma_3 / sigma_c + 1.0);
}

/// The m [-] for which Hoek-Brown gives sigma_1 at sigma_3 (sigma_3 > 0) with uniaxial strength
/// sigma_c (all [Pa]); negative when sigma_1 - sigma_3 is below sigma_c.
inline double hoek_brown_m(double sigma_c, double sigma_3, double sigma_1) {
  const double deviator = (sigma_1 - sigma_3) / sigma_c;
  return (deviator * deviator - 1.0) * sigma_c / sigma_3;
}

}  // namespace rockdem::calibrate
