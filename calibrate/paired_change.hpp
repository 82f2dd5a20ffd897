#pragma once
// A verification rerun against the per-packing values a parameter file stores, packing by
// packing. Pairing cancels the packings' own scatter (σt several per cent from packing to
// packing) so that a change of a per cent, such as a loading rate's (docs/performance.md,
// "The slit rock's rate"), stands out of the noise with a few packings.
#include <cstdint>
#include <vector>

#include "calibrate/calibration.hpp"

namespace rockdem::calibrate {

struct PairedChange {
  int pairs = 0;         ///< packings in both sets
  double mean = 0;       ///< mean change: relative [-], or absolute for ν [-]
  double std_error = 0;  ///< standard error of the mean [-]; 0 with fewer than two pairs
};

struct AchievedChange {
  PairedChange E, nu, sigma_c, sigma_t;  ///< relative; ν absolute
  PairedChange sigma_1;  ///< relative; no pairs unless both sides ran the triaxial prisms
};

/// The change of `rerun` (one value per packing of `rerun_seeds`) against `stored` (one per
/// packing of `stored_seeds`) over the packings both hold: rerun/stored − 1 when `relative`,
/// rerun − stored otherwise. Throws std::invalid_argument where a list's length is not its
/// seeds'.
PairedChange paired_change(const std::vector<std::uint64_t>& stored_seeds,
                           const std::vector<double>& stored,
                           const std::vector<std::uint64_t>& rerun_seeds,
                           const std::vector<double>& rerun, bool relative);

/// paired_change for E, σc, σt (relative) and ν (absolute) from the statistics' values, and for
/// the triaxial σ1 (relative) where both hold values for it. E and ν pair over each side's
/// `elastic_seeds` where it has them.
AchievedChange achieved_change(const std::vector<std::uint64_t>& stored_seeds,
                               const Achieved& stored,
                               const std::vector<std::uint64_t>& rerun_seeds,
                               const Achieved& rerun);

}  // namespace rockdem::calibrate
