#pragma once
// `rockdem calibrate` and `rockdem verify`.
#include "app/cli.hpp"

namespace rockdem::app {

/// Exit code: 0 calibrated, 3 unreachable, 1 calibrated but not verified within tolerance.
int run_calibrate(const CommandLine& cl);

/// Exit code: 0 within tolerance, 3 outside it.
int run_verify(const CommandLine& cl);

}  // namespace rockdem::app
