#include "calibrate/lab_ucs.hpp"

#include <numbers>

#include "calibrate/lab_measure.hpp"
#include "calibrate/lab_scene.hpp"

namespace rockdem::calibrate {

namespace {
double section_area(const Container& c) {
  switch (c.shape) {
    case Shape::kCylinder:
    case Shape::kDisc:
      return std::numbers::pi * 0.25 * c.diameter * c.diameter;
    case Shape::kPrism:
      return c.width * c.width;
    case Shape::kBox:
      return c.width * c.thickness;
  }
  return 0.0;
}
}  // namespace

LabResult run_ucs(const LabConfig& config) {
  LabResult result;
  LabScene scene = make_lab_scene(config, 2, &result);
  const double area = section_area(scene.specimen.container);
  // Gauge: the middle half of the height, away from the platens' end effects.
  const double h = scene.length;
  StrainGauge gauge(scene.simulation->particles(), 2, 0.25 * h, 0.75 * h);
  const auto* sim = scene.simulation.get();
  run_loading(
      config, scene, [&](double force) { return force / area; },
      [&](LabSample& s) {
        s.axial_strain = gauge.axial_strain(sim->particles());
        s.lateral_strain = gauge.lateral_strain(sim->particles());
      },
      &result);
  std::vector<double> stress, axial, lateral, platen;
  for (const auto& s : result.curve) {
    stress.push_back(s.stress);
    axial.push_back(s.axial_strain);
    lateral.push_back(s.lateral_strain);
    platen.push_back(s.platen_strain);
  }
  result.sigma_c = stress[result.peak_index];
  const auto [first, last] =
      fit_window(stress, result.peak_index, config.loading.fit_low, config.loading.fit_high);
  result.fit_first = first;
  result.fit_last = last;
  if (last > first) {
    const auto n = last - first;
    result.E = least_squares_slope(std::span(axial).subspan(first, n),
                                   std::span(stress).subspan(first, n));
    result.E_platen = least_squares_slope(std::span(platen).subspan(first, n),
                                          std::span(stress).subspan(first, n));
    // Both strains are positive in the physical sense (shortening, expansion): nu is the slope.
    result.nu = least_squares_slope(std::span(axial).subspan(first, n),
                                    std::span(lateral).subspan(first, n));
  }
  return result;
}

}  // namespace rockdem::calibrate
