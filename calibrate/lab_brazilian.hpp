#pragma once
// Virtual Brazilian test: a disc (axis z, thickness t) compressed along y between two rigid
// platens bearing on loading flats (specimen.flat_angle, 20 degrees by default), so the load
// is spread over several spheres instead of crushing the one at the top.
// sigma_t = k 2 F_peak / (pi D t), k the flattened disc's factor (calibrate/flat_disc.hpp);
// a disc whose failure does not start at its centre is flagged (LabResult::centre_split).
#include "calibrate/lab_result.hpp"

namespace rockdem::calibrate {

LabResult run_brazilian(const LabConfig& config);

}  // namespace rockdem::calibrate
