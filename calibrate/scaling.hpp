#pragma once
// Huang's dimensional analysis of the bonded-sphere model (Huang 1999, as used by the seed
// paper). For one packing (shape, radius ratio, seed) loaded quasi-statically,
//   E r / k_n  and  nu            depend only on k_T / k_n and the friction,
//   sigma r^2 / R_n (c and t)     depend only on k_T / k_n, R_T / R_n and the friction;
// density and loading rate drop out. Calibration searches this small dimensionless space and
// recovers k_n and R_n in closed form at the chosen radius.
#include "calibrate/lab_result.hpp"

namespace rockdem::calibrate {

/// The dimensionless inputs that remain once r, k_n and R_n are scaled out.
struct DimensionlessMicro {
  double stiffness_ratio;  ///< k_T / k_n [-]
  double strength_ratio;   ///< R_T / R_n [-]
  double friction;         ///< sphere-sphere Coulomb coefficient [-]
};

/// The dimensionless macro response of a packing to a DimensionlessMicro point.
struct DimensionlessMacro {
  double modulus = 0;      ///< E r / k_n [-]
  double poisson = 0;      ///< nu [-]
  double compressive = 0;  ///< sigma_c r^2 / R_n [-]
  double tensile = 0;      ///< sigma_t r^2 / R_n [-]
};

/// Micro-parameters in SI.
struct MicroParameters {
  double k_n, k_T;  ///< [N/m]
  double R_n, R_T;  ///< [N]
  double friction;  ///< [-]
};

/// Scales macro properties E [Pa], sigma [Pa] measured with k_n [N/m], R_n [N] and mean
/// radius r [m] to dimensionless form.
DimensionlessMacro to_dimensionless(double E, double nu, double sigma_c, double sigma_t, double k_n,
                                    double R_n, double r);

/// The micro-parameters at radius r [m] that give modulus E [Pa] and tensile strength
/// sigma_t [Pa] for a packing whose response at `point` is `response`:
/// k_n = E r / (E r / k_n), R_n = sigma_t r^2 / (sigma_t r^2 / R_n), then the ratios.
MicroParameters micro_for_targets(const DimensionlessMicro& point,
                                  const DimensionlessMacro& response, double E, double sigma_t,
                                  double r);

}  // namespace rockdem::calibrate
