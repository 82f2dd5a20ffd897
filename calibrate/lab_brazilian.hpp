#pragma once
// Virtual Brazilian test: a disc (axis z, thickness t) compressed along y between two rigid
// platens bearing on loading flats (specimen.flat_angle, 20 degrees by default), so the load
// is spread over several spheres instead of crushing the one at the top.
// sigma_t = 2 F_peak / (pi D t).
#include "calibrate/lab_result.hpp"

namespace rockdem::calibrate {

LabResult run_brazilian(const LabConfig& config);

}  // namespace rockdem::calibrate
