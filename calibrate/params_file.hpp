#pragma once
// PARAMS.yaml: the calibrated micro-parameters with units, the specimen and loading settings
// the fit held, the targets, what was achieved, the cost and the provenance. Its `material:`
// section is a valid `material:` of a UCS, Brazilian or cutting configuration.
#include <string>

#include "calibrate/calibration.hpp"
#include "calibrate/paired_change.hpp"
#include "calibrate/target.hpp"
#include "calibrate/verification_noise.hpp"

namespace rockdem::calibrate {

struct ParamsProvenance {
  std::string target_file;
  std::string command;
  int threads = 1;
  double wall_seconds = 0;  ///< whole calibration [s]
};

/// Writes PARAMS.yaml atomically.
void write_params(const std::string& path, const CalibrationTarget& target,
                  const CalibrationOptions& options, const CalibrationOutcome& outcome,
                  const ParamsProvenance& provenance);

/// What `rockdem verify` needs back from a PARAMS.yaml.
struct ParamsFile {
  std::string rock;
  std::string status;
  MicroParameters micro;
  CalibrationSetup setup;
  CalibrationTarget target;  ///< E, nu, sigma_c, sigma_t and tolerance
  std::vector<std::uint64_t> fit_seeds, verify_seeds;
  /// The packings the fit's E and ν were measured on (`fitting.achieved.elastic_packings`);
  /// empty where the file used the full runs alone.
  std::vector<std::uint64_t> fit_elastic_seeds;
  /// What the file's own verification measured, one value per verify_seeds packing [Pa], [-]
  /// (`achieved.*.values`); empty statistics where the file stores none.
  Achieved verified;
};

/// Reads and validates PARAMS.yaml; throws io::InputError naming file, key and range.
ParamsFile read_params(const io::ConfigNode& root);

/// REPORT.yaml of `rockdem verify`: the dimensionless rate it ran at, achieved (mean, std, n,
/// values), target, and, where it reran packings the file verified, `change_against_file`;
/// `noise`, where the rerun measured a scatter.
std::string verify_report_yaml(const ParamsFile& params, const Achieved& achieved,
                               const std::vector<std::uint64_t>& seeds, bool within,
                               double dimensionless_rate, const AchievedChange& change,
                               const AchievedNoise& noise);

}  // namespace rockdem::calibrate
