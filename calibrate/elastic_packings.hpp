#pragma once
// E and ν on more packings than the full tests. The packing-to-packing scatter of E (about 2 % a
// packing at 14 particles across) is a property of the packing, not of the failure: an
// elastic-only test on the same packing tracks its full test's E within a few tenths of a per
// cent, at a fifth to a third of its cost. So the full tests' E and ν on n packings are carried to
// N > n packings by elastic-only tests on all N (the n first): the ratio (E) and difference (ν) of
// the full tests to the elastic tests on the n shared packings, applied to the N elastic
// values. The mean is then the ratio estimate mean_full(n) x mean_elastic(N)/mean_elastic(n),
// whose scatter is the N packings' (docs/calibration.md, "Elastic packings").
#include <cstdint>
#include <vector>

#include "calibrate/calibration.hpp"
#include "calibrate/journal.hpp"
#include "calibrate/probe.hpp"

namespace rockdem::calibrate {

/// `full`, then the seeds after its largest that are in neither `full` nor `avoid`, `count` in
/// all; `full` alone when count <= its size. Throws std::invalid_argument past kMaxPackingSeed.
std::vector<std::uint64_t> elastic_seeds(const std::vector<std::uint64_t>& full, int count,
                                         const std::vector<std::uint64_t>& avoid);

/// The full tests' E [Pa] and ν on n packings carried over to N elastic-only tests' values
/// (the n first on the same packings): `E` and `nu` receive one value per elastic packing,
/// elastic_E[i] x factor and elastic_nu[i] + offset. Throws std::invalid_argument when there
/// are fewer elastic values than full ones, or none.
ElasticCarry carry_to_elastic_packings(const std::vector<double>& full_E,
                                       const std::vector<double>& full_nu,
                                       const std::vector<double>& elastic_E,
                                       const std::vector<double>& elastic_nu, Statistic* E,
                                       Statistic* nu);

/// Elastic-only probes with `micro` on each seed, journaled, in one balanced set of runs.
std::vector<ProbeResult> run_elastic_probes(const CalibrationSetup& setup,
                                            const MicroParameters& micro,
                                            const std::vector<std::uint64_t>& seeds,
                                            Journal& journal);

}  // namespace rockdem::calibrate
