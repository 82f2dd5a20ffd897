#pragma once
// `rockdem stability`: where the critical-time-step estimate is safe. Sweeps the step as a
// multiple of the estimate over stiffness ratios, radius ratios and damping on a small bonded
// cylinder under load, then fast platen impacts and unbonded initial overlaps, and records
// for each run whether it stayed stable, how the energy balance closed, and what stopped it.
#include "app/cli.hpp"

namespace rockdem::app {

int run_stability_sweep(const CommandLine& cl);

}  // namespace rockdem::app
