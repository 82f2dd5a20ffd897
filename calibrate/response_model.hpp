#pragma once
// Smooth curves through the simulated dimensionless points, fitted by Ceres. They are the
// surrogate the search runs on: each DEM probe adds points and the curves are refitted.
//
//   nu(s)        = (c - s) / (a + b s)            s = k_T / k_n; nu -> 0 near s = c (~1)
//   E r / k_n(s) = A (1 + B s) / (1 + C s)        stiffening with the tangential springs
//   sigma r^2 / R_n (q, z) = S (1 - exp(-a q)) exp(g z)
//                                                  q = R_T / R_n; saturates once no bond
//                                                  fails in shear (tension governs);
//                                                  z = ln(beta / beta_0), beta = R_n/(k_n r)
//                                                  the bond's breaking stretch (see
//                                                  docs/calibration.md: Huang's scaling holds
//                                                  only as beta -> 0)
// The forms are those of the micromechanical estimates of random packings (Liao et al. 1997
// for E and nu) generalised by one coefficient each, and a saturating strength.
#include <array>
#include <vector>

namespace rockdem::calibrate {

struct CurvePoint {
  double x;       ///< the ratio (s or q) [-]
  double y;       ///< the response, mean over the fitting packings [-]
  double weight;  ///< 1 / (uncertainty of y)
  double z = 0;   ///< second variable (strengths: ln of the breaking stretch over a reference)
};

/// A fitted one-variable curve.
class ResponseCurve {
 public:
  enum class Form { kPoisson, kModulus, kStrength };
  explicit ResponseCurve(Form form);
  /// Least-squares fit (Ceres, Levenberg-Marquardt) to at least one point; with fewer points
  /// than coefficients the extra coefficients keep their physically motivated defaults.
  void fit(const std::vector<CurvePoint>& points);
  double operator()(double x, double z = 0.0) const;
  const std::array<double, 3>& coefficients() const { return c_; }
  Form form() const { return form_; }

 private:
  Form form_;
  std::array<double, 3> c_;
};

}  // namespace rockdem::calibrate
