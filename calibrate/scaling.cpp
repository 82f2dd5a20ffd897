#include "calibrate/scaling.hpp"

namespace rockdem::calibrate {

DimensionlessMacro to_dimensionless(double E, double nu, double sigma_c, double sigma_t, double k_n,
                                    double R_n, double r) {
  DimensionlessMacro d;
  d.modulus = E * r / k_n;
  d.poisson = nu;
  d.compressive = sigma_c * r * r / R_n;
  d.tensile = sigma_t * r * r / R_n;
  return d;
}

MicroParameters micro_for_targets(const DimensionlessMicro& point,
                                  const DimensionlessMacro& response, double E, double sigma_t,
                                  double r) {
  MicroParameters m;
  m.k_n = E * r / response.modulus;
  m.k_T = point.stiffness_ratio * m.k_n;
  m.R_n = sigma_t * r * r / response.tensile;
  m.R_T = point.strength_ratio * m.R_n;
  m.friction = point.friction;
  return m;
}

}  // namespace rockdem::calibrate
