#pragma once
// Writes a laboratory result: RESULT.yaml (the contract later issues rely on), the curve as
// CSV and PNG, bond breaks as CSV and PNG, particle states as HDF5 + XDMF. All atomic.
#include <yaml-cpp/yaml.h>

#include <string>

#include "calibrate/lab_config.hpp"
#include "calibrate/lab_result.hpp"

namespace rockdem::calibrate {

struct RunInfo {
  std::string config_file;
  int threads = 1;
  std::string command_line;
  std::vector<std::string> inputs;  ///< every file read (config, packing), hashed in provenance
};

/// Writes everything next to result_path (files named after its stem).
void write_lab_result(const std::string& result_path, const LabConfig& config,
                      const LabResult& result, const RunInfo& info);

/// The `provenance:` entry every result file carries: rockdem version, commit, date, command,
/// and a content hash of each input file and of all of them with the command line.
void emit_provenance(YAML::Emitter& y, const std::string& command_line,
                     const std::vector<std::string>& inputs);
/// The `inputs:` and `input_hash:` entries of a provenance mapping.
void emit_input_hashes(YAML::Emitter& y, const std::string& command_line,
                       const std::vector<std::string>& inputs);

/// A short human-readable table for the terminal.
std::string summarize(const LabResult& result);

}  // namespace rockdem::calibrate
