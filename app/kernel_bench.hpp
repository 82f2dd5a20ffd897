#pragma once
// `rockdem bench` without a config: kernel speed on bonded cylinders of several sizes and
// thread counts, the time per pass, memory per particle, and the machine's memory bandwidth,
// for the hardware-limit estimate of docs/performance.md.
#include "app/cli.hpp"

namespace rockdem::app {

int run_kernel_bench(const CommandLine& cl);

}  // namespace rockdem::app
