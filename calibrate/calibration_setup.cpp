#include "calibrate/calibration_setup.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

namespace rockdem::calibrate {

double CalibrationSetup::strain_rate(double k_n, double R_n, double length, double rate) const {
  const double stretch = R_n / (k_n * radius);
  return rate * stretch / (length * std::sqrt(density * radius / k_n));
}

LabConfig lab_config_for(const CalibrationSetup& s, const MicroParameters& m, std::uint64_t seed,
                         LabTest test, ProbeKind kind) {
  const bool triaxial = test == LabTest::kTriaxial;
  const bool ucs = test == LabTest::kUcs || triaxial;  // the same specimen size and loading
  YAML::Node n;
  auto material = n["material"];
  const bool elastic = kind == ProbeKind::kElastic;
  // Elastic runs must not break: strengths far beyond any force the small strain can cause.
  material["k_n"] = m.k_n;
  material["k_T"] = m.k_T;
  material["R_n"] = elastic ? m.k_n * s.radius * 1e3 : m.R_n;
  material["R_T"] = elastic ? m.k_n * s.radius * 1e3 : m.R_T;
  material["friction"] = m.friction;
  material["rolling_friction"] = s.rolling_friction;
  material["density"] = s.density;
  auto specimen = n["specimen"];
  specimen["packing"] = "random";
  if (triaxial) {
    specimen["shape"] = "prism";
    specimen["width"] = s.diameter();
  } else {
    specimen["shape"] = ucs ? "cylinder" : "disc";
    specimen["diameter"] = s.diameter();
  }
  specimen["height"] = ucs ? s.ucs_height() : s.disc_thickness();
  specimen["radius"] = s.radius;
  specimen["radius_ratio"] = s.radius_ratio;
  specimen["seed"] = seed;
  specimen["bond_gap"] = s.bond_gap;
  specimen["slit_fraction"] = s.slit_fraction;
  auto loading = n["loading"];
  const double length = ucs ? s.ucs_height() : s.diameter();
  loading["strain_rate"] = s.strain_rate(m.k_n, m.R_n, length, rate_for(s, kind));
  loading["approach_factor"] = s.approach_factor;
  loading["control"] = loading_control_name(s.control);
  if (elastic) {
    if (!(s.elastic_strain > 0.0)) throw std::invalid_argument("elastic_strain not set");
    loading["max_strain"] = s.elastic_strain;
    // The peak of an unbreakable specimen is the last sample: fit past the ramp.
    loading["fit_low"] = 0.3;
    loading["fit_high"] = 0.9;
  } else if (triaxial) {
    if (!(s.confining_stress > 0.0)) throw std::invalid_argument("confining_stress not set");
    loading["stop_fraction"] = s.triaxial_stop_fraction;
    loading["confining_stress"] = s.confining_stress;
  } else {
    loading["stop_fraction"] = s.stop_fraction;
  }
  n["damping"]["local"] = s.local_damping;
  n["time_step"]["safety"] = s.time_step_safety;
  n["time_step"]["estimate"] = kernel::time_step_estimate_name(s.time_step_estimate);
  n["output"]["snapshot"] = false;
  n["output"]["plot"] = false;
  n["output"]["samples"] = 1000;
  return read_lab_config(io::ConfigNode(n, "<calibration>", ""), test);
}

CalibrationSetup elastic_packing_setup(const CalibrationSetup& s) {
  CalibrationSetup e = s;
  if (s.elastic_packing_strain > 0.0) e.elastic_strain = s.elastic_packing_strain;
  return e;
}

std::string disc_packing_out_of_range(const std::vector<std::uint64_t>& seeds,
                                      int discs_per_packing) {
  const auto limit = static_cast<std::uint64_t>(kMaxPackingSeed);
  for (std::uint64_t s : seeds)
    if (const std::uint64_t last = disc_seed(s, discs_per_packing - 1); last > limit)
      return "seed " + std::to_string(s) + " with discs_per_packing " +
             std::to_string(discs_per_packing) + " gives disc packing " + std::to_string(last) +
             ", outside [0, " + std::to_string(limit) + "]";
  return "";
}

std::string shared_packing(const std::vector<std::uint64_t>& fit_seeds,
                           const std::vector<std::uint64_t>& verify_seeds, int discs_per_packing) {
  std::map<std::uint64_t, std::string> fitting;  // packing -> which fitting disc it is
  for (std::uint64_t f : fit_seeds)
    for (int j = 0; j < discs_per_packing; ++j)
      fitting.emplace(disc_seed(f, j),
                      "disc " + std::to_string(j) + " of fitting seed " + std::to_string(f));
  for (std::uint64_t v : verify_seeds)
    for (int i = 0; i < discs_per_packing; ++i)
      if (auto hit = fitting.find(disc_seed(v, i)); hit != fitting.end())
        return "disc " + std::to_string(i) + " of seed " + std::to_string(v) + " is packing " +
               std::to_string(hit->first) + ", also " + hit->second;
  return "";
}

}  // namespace rockdem::calibrate
