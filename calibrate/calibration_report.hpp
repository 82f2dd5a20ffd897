#pragma once
// The calibration's evidence for a person: a Markdown report next to PARAMS.yaml with the
// sampled dimensionless points and the fitted curves (PNG), the verification tests' curves,
// and the targets against what was achieved.
#include <string>

#include "calibrate/calibration.hpp"

namespace rockdem::calibrate {

void write_calibration_report(const std::string& report_path, const CalibrationTarget& target,
                              const CalibrationOptions& options, const CalibrationOutcome& outcome,
                              const std::string& params_path);

}  // namespace rockdem::calibrate
