#pragma once
// One DEM measurement of the dimensionless response at a point, on one packing, journaled:
// a run already in the journal is read back instead of simulated.
#include <cstdint>
#include <string>

#include "calibrate/calibration_setup.hpp"
#include "calibrate/journal.hpp"

namespace rockdem::calibrate {

struct ProbeResult {
  DimensionlessMacro response;  ///< elastic probes leave compressive and tensile at 0
  double seconds = 0;           ///< wall time of the DEM runs [s] (as first run, if journaled)
  double steps = 0;             ///< time steps of all its tests
  int dem_runs = 0;             ///< laboratory tests this probe ran (0 if journaled)
  bool from_journal = false;
  /// Brazilian discs that did not split from their centre (see DiscMean in probe.cpp).
  int off_centre_discs = 0;
};

/// Everything a probe's result depends on, as text: the journal key.
std::string probe_key(const CalibrationSetup& setup, const MicroParameters& micro,
                      std::uint64_t seed, ProbeKind kind);

/// Runs (or reads back) the probe with these micro-parameters. The response is reported in
/// dimensionless form; it depends on k_n and R_n only through the breaking stretch
/// R_n / (k_n r), which the driver sets to its best estimate of the final one.
ProbeResult run_probe(const CalibrationSetup& setup, const MicroParameters& micro,
                      std::uint64_t seed, ProbeKind kind, Journal& journal);

}  // namespace rockdem::calibrate

namespace rockdem::calibrate {

struct VerificationResult {
  double E = 0, nu = 0, sigma_c = 0, sigma_t = 0;  ///< [Pa], [-]
  double sigma_1 = 0;  ///< the triaxial test's peak axial stress [Pa]; 0 when none ran
  double seconds = 0;
  int tests_run = 0;  ///< laboratory tests simulated for it (0 if all journaled)
  /// Brazilian discs that did not split from their centre (see DiscMean in probe.cpp).
  int off_centre_discs = 0;
  bool from_journal() const { return tests_run == 0; }  ///< every test read back
};

/// The full UCS and Brazilian tests (ProbeKind::kVerify) with micro-parameters `micro`, and
/// the triaxial test when the setup has a confining stress. With an output stem, each test's
/// RESULT.yaml, curves (CSV, PNG) and breaks go to STEM_ucs.yaml, STEM_brazilian.yaml,
/// STEM_triaxial.yaml and their companions.
VerificationResult run_verification(const CalibrationSetup& setup, const MicroParameters& micro,
                                    std::uint64_t seed, Journal& journal,
                                    const std::string& output_stem = "");

}  // namespace rockdem::calibrate
