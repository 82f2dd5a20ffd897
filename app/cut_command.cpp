#include "app/cut_command.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>

#include "cutting/cut_report.hpp"
#include "cutting/cut_run.hpp"
#include "io/config_node.hpp"
#include "io/content_hash.hpp"

namespace rockdem::app {
namespace {

// Every file the case reads, for the result's provenance and the restart check.
std::vector<std::string> case_inputs(const std::string& config_file, const cutting::CutConfig& c) {
  std::vector<std::string> files{config_file};
  if (!c.rock.params_file.empty()) files.push_back(c.rock.params_file);
  if (c.tool.kind == cutting::ToolKind::kStl) files.push_back(c.tool.stl_file);
  return files;
}

}  // namespace

int run_cut_command(const CommandLine& cl) {
  if (cl.threads > 0) omp_set_num_threads(cl.threads);
  io::ConfigNode root = io::ConfigNode::load_file(cl.config);
  for (const auto& [key, value] : cl.sets) root.set(key, value);
  if (cl.seed) root.set("block.seed", std::to_string(*cl.seed));
  const cutting::CutConfig config = cutting::read_cut_config(root);
  const std::string output =
      cl.output.empty()
          ? "results/" + std::filesystem::path(cl.config).stem().string() + "_cut.yaml"
          : cl.output;
  const std::filesystem::path folder = std::filesystem::path(output).parent_path();
  const std::string stem = std::filesystem::path(output).stem().string();
  std::string overrides;
  for (const auto& [key, value] : cl.sets) overrides += key + "=" + value + "\n";
  if (cl.seed) overrides += "seed=" + std::to_string(*cl.seed) + "\n";
  const std::vector<std::string> inputs = case_inputs(cl.config, config);
  cutting::CutRunFiles files;
  files.snapshot_base = config.output.snapshots > 0 ? (folder / (stem + "_snap")).string() : "";
  files.checkpoint = (folder / (stem + "_checkpoint.h5")).string();
  files.restart = cl.restart;
  files.input_hash = io::inputs_hash(inputs, overrides);
  if (!files.restart.empty()) cutting::check_restart(config, files);  // before writing anything
  if (!folder.empty()) std::filesystem::create_directories(folder);
  const cutting::CutResult result = cutting::run_cut(config, files);
  cutting::write_cut_result(output, config, result,
                            {cl.config, cl.joined, omp_get_max_threads(), inputs});
  std::filesystem::remove(files.checkpoint);  // the result supersedes it
  std::printf("%s\nresult: %s\n", cutting::summarize_cut(config, result).c_str(), output.c_str());
  return 0;
}

}  // namespace rockdem::app
