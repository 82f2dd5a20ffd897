#pragma once
// Writes a cutting result: RESULT.yaml (forces, analytical comparison, energy, chips, cost,
// provenance), the force history as CSV and PNG, the chips as CSV and a size-distribution
// PNG, and an XDMF series of the snapshots. All atomic.
#include <string>

#include "cutting/cut_config.hpp"
#include "cutting/cut_run.hpp"

namespace rockdem::cutting {

struct CutRunInfo {
  std::string config_file;
  std::string command_line;
  int threads = 1;
  std::vector<std::string> inputs;  ///< case, parameter and tool files, hashed in provenance
};

void write_cut_result(const std::string& result_path, const CutConfig& c, const CutResult& r,
                      const CutRunInfo& info);

/// A few lines for the terminal.
std::string summarize_cut(const CutConfig& c, const CutResult& r);

/// The analytical models' cutting (pick) or normal and rolling (disc) forces for this case;
/// empty if the rock's strengths are unknown.
struct AnalyticalComparison {
  bool available = false;
  double evans = 0, goktan = 0;                             ///< pick: F_C [N]
  double csm_normal = 0, csm_rolling = 0, csm_spacing = 0;  ///< disc [N], [m]
};
AnalyticalComparison analytical_forces(const CutConfig& c);

}  // namespace rockdem::cutting
