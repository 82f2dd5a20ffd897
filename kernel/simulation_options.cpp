#include "kernel/simulation_options.hpp"

#include <cmath>
#include <sstream>

namespace rockdem::kernel {
namespace {
bool check(bool ok, const char* field, const char* range, double value, std::string* error) {
  if (ok) return true;
  std::ostringstream s;
  s << field << " = " << value << " is outside " << range;
  *error = s.str();
  return false;
}
}  // namespace

const char* time_step_estimate_name(TimeStepEstimate e) {
  switch (e) {
    case TimeStepEstimate::kElement:
      return "element";
    case TimeStepEstimate::kPair:
      return "pair";
    case TimeStepEstimate::kSpectral:
      return "spectral";
  }
  return "element";
}

TimeStepEstimate parse_time_step_estimate(const std::string& name) {
  if (name == "pair") return TimeStepEstimate::kPair;
  if (name == "spectral") return TimeStepEstimate::kSpectral;
  return TimeStepEstimate::kElement;
}

bool SimulationOptions::IsValid(std::string* error) const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  return check(positive(bond.k_n), "bond.k_n", "(0, inf) N/m", bond.k_n, error) &&
         check(positive(bond.k_T), "bond.k_T", "(0, inf) N/m", bond.k_T, error) &&
         check(positive(bond.R_n), "bond.R_n", "(0, inf) N", bond.R_n, error) &&
         check(positive(bond.R_T), "bond.R_T", "(0, inf) N", bond.R_T, error) &&
         check(friction >= 0.0 && std::isfinite(friction), "friction", "[0, inf)", friction,
               error) &&
         check(flat_joint.elements == 0 ||
                   (flat_joint.elements >= 3 && flat_joint.elements <= kMaxFlatJointElements),
               "flat_joint.elements", "0 or [3, 8]", flat_joint.elements, error) &&
         check(flat_joint.radius_factor > 0.0 && flat_joint.radius_factor <= 1.0,
               "flat_joint.radius_factor", "(0, 1]", flat_joint.radius_factor, error) &&
         check(rolling_friction >= 0.0 && rolling_friction <= 10.0, "rolling_friction", "[0, 10]",
               rolling_friction, error) &&
         check(local_damping >= 0.0 && local_damping < 1.0, "local_damping", "[0, 1)",
               local_damping, error) &&
         check(viscous_damping >= 0.0 && viscous_damping <= 1.0, "viscous_damping", "[0, 1]",
               viscous_damping, error) &&
         check(time_step_safety > 0.0 && time_step_safety <= 10.0, "time_step_safety", "(0, 10]",
               time_step_safety, error) &&
         check(spectral_interval >= 1 && spectral_interval <= 1000, "spectral_interval",
               "[1, 1000]", spectral_interval, error) &&
         check(fixed_time_step >= 0.0 && std::isfinite(fixed_time_step), "fixed_time_step",
               "[0, inf) s", fixed_time_step, error) &&
         check(skin >= 0.0 && std::isfinite(skin), "skin", "[0, inf) m", skin, error) &&
         check(parallel_threshold >= 0, "parallel_threshold", "[0, inf)",
               static_cast<double>(parallel_threshold), error);
}

}  // namespace rockdem::kernel
