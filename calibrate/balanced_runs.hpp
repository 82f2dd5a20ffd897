#pragma once

#include <cstddef>
#include <functional>

namespace rockdem::calibrate {

/// Runs job(0) ... job(n - 1), independent DEM runs, on every OpenMP thread and rethrows the
/// first exception once all have finished. Whole rounds of runs go one per thread (a run on
/// one thread each scales better than threads inside one run); the runs left over, fewer than
/// the threads, go one after another with the kernel's loops on every thread, so that no
/// thread idles through the last round (3 packings on 2 cores: the third run on both).
/// A run's result does not depend on its thread count (docs/performance.md), so neither do
/// the results of the batch.
void run_balanced(std::size_t n, const std::function<void(std::size_t)>& job);

}  // namespace rockdem::calibrate
