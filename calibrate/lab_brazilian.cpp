#include "calibrate/lab_brazilian.hpp"

#include <cmath>
#include <numbers>

#include "calibrate/flat_disc.hpp"
#include "calibrate/lab_notch.hpp"
#include "calibrate/lab_scene.hpp"

namespace rockdem::calibrate {

LabResult run_brazilian(const LabConfig& config) {
  LabResult result;
  LabScene scene = make_lab_scene(config, 1, &result);
  const auto& c = scene.specimen.container;
  const double D = c.diameter, t = c.height;
  const double notch = 0.5 * config.specimen.notch_length;
  if (notch > 0.0)
    result.notch_bonds = scene.simulation->release_bonds(
        crosses_notch(scene.simulation->particles().position, notch));
  // The stress at the disc's centre, flats included (calibrate/flat_disc.hpp).
  const double k = flat_disc_factor(c.flat_angle);
  run_loading(
      config, scene, [&](double force) { return k * 2.0 * force / (std::numbers::pi * D * t); },
      [](LabSample&) {}, &result);
  result.sigma_t = result.curve[result.peak_index].stress;
  if (notch > 0.0)
    result.fracture_toughness = notched_disc_stress_intensity(result.peak_force, notch, 0.5 * D, t);

  // Where does failure start? Breaks before the peak, by distance from the disc axis.
  const double peak_time = result.curve[result.peak_index].time;
  std::vector<double> rho;
  for (const auto& b : result.breaks)
    if (b.time <= peak_time) rho.push_back(std::hypot(b.position[0], b.position[1]) / (0.5 * D));
  if (!rho.empty()) {
    const std::size_t first =
        std::max<std::size_t>(std::min<std::size_t>(5, rho.size()), rho.size() / 10);
    double sum = 0.0;
    for (std::size_t k = 0; k < first; ++k) sum += rho[k];
    result.first_breaks_radius = sum / first;
    std::size_t first_central = 0;
    for (std::size_t k = 0; k < first; ++k) first_central += rho[k] < 0.5;
    result.first_breaks_central_fraction = static_cast<double>(first_central) / first;
    std::size_t central = 0;
    for (double r : rho) central += r < 0.5;
    result.prepeak_breaks_central_fraction = static_cast<double>(central) / rho.size();
  }
  // No break before the peak: nothing started anywhere else either.
  result.centre_split = !(result.prepeak_breaks_central_fraction < kCentreSplitShare);
  return result;
}

}  // namespace rockdem::calibrate
