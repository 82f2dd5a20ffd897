#include "calibrate/balanced_runs.hpp"

#include <omp.h>

#include <algorithm>
#include <exception>
#include <vector>

namespace rockdem::calibrate {

void run_balanced(std::size_t n, const std::function<void(std::size_t)>& job) {
  std::vector<std::exception_ptr> errors(n);
  const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  const std::size_t whole_rounds = n - n % threads;
  const auto guarded = [&](std::size_t i) {
    try {
      job(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t i = 0; i < whole_rounds; ++i) guarded(i);
  for (std::size_t i = whole_rounds; i < n; ++i) guarded(i);
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace rockdem::calibrate
