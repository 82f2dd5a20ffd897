// rockdem: DEM calibration and rock-cutting toolkit. See README.md and docs/.
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/calibrate_commands.hpp"
#include "app/cli.hpp"
#include "app/cut_command.hpp"
#include "app/kernel_bench.hpp"
#include "app/stability_sweep.hpp"
#include "calibrate/lab_brazilian.hpp"
#include "calibrate/lab_report.hpp"
#include "calibrate/lab_triaxial.hpp"
#include "calibrate/lab_ucs.hpp"
#include "io/config_node.hpp"
#include "io/errors.hpp"

namespace {

using namespace rockdem;

// The benchmark's built-in scene: the paper's sandstone in a cylinder of ~5,000 spheres.
constexpr const char* kBenchConfig = R"(
material: {k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 86 N, friction: 0.5, density: 2500 kg/m^3}
specimen: {packing: random, shape: cylinder, diameter: 20 mm, height: 40 mm, radius: 0.7 mm, radius_ratio: 1.5, seed: 1}
output: {snapshot: false, plot: false}
)";

io::ConfigNode load_config(const app::CommandLine& cl) {
  io::ConfigNode root =
      cl.config.empty() ? io::ConfigNode(YAML::Load(kBenchConfig), "<built-in bench config>", "")
                        : io::ConfigNode::load_file(cl.config);
  for (const auto& [key, value] : cl.sets) root.set(key, value);
  if (cl.seed) root.set("specimen.seed", std::to_string(*cl.seed));
  return root;
}

std::string default_output(const app::CommandLine& cl) {
  return "results/" + std::filesystem::path(cl.config).stem().string() + "_" + cl.command + ".yaml";
}

// The same UCS with the contacts one at a time: the lanes must not change a bit of it.
int bench_scalar_contacts(calibrate::LabConfig config, const calibrate::LabResult& lanes) {
  config.kernel.contact_lanes = false;
  const calibrate::LabResult scalar = calibrate::run_ucs(config);
  const bool same = scalar.steps == lanes.steps && scalar.sigma_c == lanes.sigma_c &&
                    scalar.E == lanes.E && scalar.nu == lanes.nu &&
                    scalar.breaks.size() == lanes.breaks.size() &&
                    scalar.energy.kinetic == lanes.energy.kinetic;
  std::printf("bench: contacts one at a time %.2f s, in SIMD lanes %.2f s: lanes %.2fx; %s\n",
              scalar.wall_seconds, lanes.wall_seconds, scalar.wall_seconds / lanes.wall_seconds,
              same ? "the same result" : "WARNING: the results differ");
  return same ? 0 : 1;
}

int run(const app::CommandLine& cl) {
  if (cl.threads > 0) omp_set_num_threads(cl.threads);
  const int threads = omp_get_max_threads();
  const auto test = cl.command == "brazilian"  ? calibrate::LabTest::kBrazilian
                    : cl.command == "triaxial" ? calibrate::LabTest::kTriaxial
                                               : calibrate::LabTest::kUcs;
  const calibrate::LabConfig config = calibrate::read_lab_config(load_config(cl), test);
  const std::string output = cl.output.empty() ? default_output(cl) : cl.output;
  const calibrate::LabResult result =
      test == calibrate::LabTest::kBrazilian  ? calibrate::run_brazilian(config)
      : test == calibrate::LabTest::kTriaxial ? calibrate::run_triaxial(config)
                                              : calibrate::run_ucs(config);
  if (cl.command == "bench") {
    std::printf("bench: %d particles, %d bonds, %ld steps, %d thread(s)\n", result.particles,
                result.bonds, result.steps, threads);
    std::printf(
        "bench: whole test %.2f s (set-up %.2f s, packing %s), %.3g particle-steps/s, "
        "%.3g bond-steps/s\n",
        result.wall_seconds + result.setup_seconds, result.setup_seconds,
        result.packing.from_cache ? "cached" : "generated",
        result.particles * static_cast<double>(result.steps) / result.wall_seconds,
        result.bonds * static_cast<double>(result.steps) / result.wall_seconds);
    std::printf("bench: E = %.4g GPa, nu = %.3f, sigma_c = %.4g MPa (stop: %s)\n", result.E / 1e9,
                result.nu, result.sigma_c / 1e6, result.stop_reason.c_str());
    if (cl.bench_scalar_contacts) return bench_scalar_contacts(config, result);
    return 0;
  }
  std::vector<std::string> inputs{cl.config};
  if (config.specimen.packing == calibrate::PackingKind::kFile)
    inputs.push_back(config.specimen.file);
  if (!config.params_file.empty()) inputs.push_back(config.params_file);
  calibrate::write_lab_result(output, config, result, {cl.config, threads, cl.joined, inputs});
  std::printf("%s\nresult: %s\n", calibrate::summarize(result).c_str(), output.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const app::CommandLine cl = app::parse_command_line(argc, argv);
    if (cl.help) {
      std::fputs(app::usage(cl.command).c_str(), stdout);
      return 0;
    }
    if (cl.command == "calibrate") return app::run_calibrate(cl);
    if (cl.command == "verify") return app::run_verify(cl);
    if (cl.command == "bench" && cl.config.empty()) return app::run_kernel_bench(cl);
    if (cl.command == "stability") return app::run_stability_sweep(cl);
    if (cl.command == "cut") return app::run_cut_command(cl);
    return run(cl);
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "rockdem: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rockdem: error: %s\n", e.what());
    return 1;
  }
}
