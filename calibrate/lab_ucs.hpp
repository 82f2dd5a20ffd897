#pragma once
// Virtual unconfined compression test: a cylinder (or prism) between two frictionless rigid
// platens closing at a constant strain rate until post-peak or loading.max_strain.
//
// E: least-squares slope of axial stress against gauge axial strain over the samples of the
//    rising branch between loading.fit_low and loading.fit_high of the peak (10-50 % default).
// nu: minus the least-squares slope of lateral against axial gauge strain, same samples.
// sigma_c: the peak axial stress, platen force over the initial cross-section.
#include "calibrate/lab_result.hpp"

namespace rockdem::calibrate {

LabResult run_ucs(const LabConfig& config);

}  // namespace rockdem::calibrate
