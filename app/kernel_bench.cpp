#include "app/kernel_bench.hpp"

#include <omp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "calibrate/lab_config.hpp"
#include "calibrate/lab_scene.hpp"
#include "io/atomic_file.hpp"
#include "io/config_node.hpp"

namespace rockdem::app {
namespace {

// The calibrated sandstone's micro-parameters (data/params/sandstone.yaml) in a 50 x 100 mm
// cylinder; the radius is set from the requested particle count.
constexpr const char* kSpecimen = R"(
material: {k_n: 9.46e7 N/m, k_T: 1.735e7 N/m, R_n: 368.8 N, R_T: 2950 N, friction: 0.5, density: 2500 kg/m^3}
specimen: {packing: random, shape: cylinder, diameter: 50 mm, height: 100 mm, radius: 1.786 mm, radius_ratio: 1.5, seed: 1}
output: {snapshot: false, plot: false}
)";

// Platen strain over the timed steps: well inside the elastic range (sigma_c/E ~ 4e-3), so
// every bond stays intact and the bench measures the bonded kernel.
constexpr double kBenchStrain = 5e-4;

struct BenchRun {
  long particles = 0, bonds = 0, contacts_touching = 0, steps = 0;
  int threads = 1;
  calibrate::ParticleOrder order = calibrate::ParticleOrder::kCellSlabs;
  std::string variant;  // what a comparison run does differently
  double seconds = 0, setup_seconds = 0, memory_bytes = 0;
  kernel::PassSeconds passes;
  double checksum = 0;    // sum of final positions: equal across thread counts if deterministic
  double probe_rate = 0;  // compute_probe_rate() on as many threads, just before the run [1/s]
};

// Square roots and multiply-adds on registers, with no memory traffic, on every thread: what
// the cores deliver at this moment [square roots/s, all threads]. Its speed-up from one thread
// to two is the most a scalar kernel can get on this VM now (vCPUs that share a core, or a
// neighbour's load, show here), which the kernel's own speed-up is to be read against.
double compute_probe_rate(int threads) {
  omp_set_num_threads(threads);
  constexpr long kIterations = 4'000'000;
  constexpr int kChains = 4;  // independent chains keep the square-root unit busy
  double best = 0.0, sink = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel reduction(+ : sink)
    {
      double x[kChains];
      for (int c = 0; c < kChains; ++c) x[c] = 1.0 + 0.1 * c + omp_get_thread_num();
      for (long k = 0; k < kIterations; ++k)
        for (double& v : x) v = std::sqrt(std::fma(v, 1.0000001, 0.5));
      for (double v : x) sink += v;
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, static_cast<double>(threads) * kIterations * kChains / s);
  }
  if (!(sink > 0.0)) std::fputs("bench: compute probe check failed\n", stderr);
  return best;
}

const char* order_name(calibrate::ParticleOrder order) {
  switch (order) {
    case calibrate::ParticleOrder::kCellSlabs:
      return "spatial";
    case calibrate::ParticleOrder::kMorton:
      return "morton";
    case calibrate::ParticleOrder::kShuffled:
      return "shuffled";
  }
  return "spatial";
}

calibrate::LabConfig bench_config(long particles, calibrate::ParticleOrder order) {
  io::ConfigNode root(YAML::Load(kSpecimen), "<built-in kernel bench>", "");
  auto c = calibrate::read_lab_config(root, calibrate::LabTest::kUcs);
  const double at_default = calibrate::estimate_particle_count(c.specimen);
  c.specimen.radius *= std::cbrt(at_default / static_cast<double>(particles));
  c.specimen.order = order;
  return c;
}

// What a comparison run does differently from the default kernel.
struct Variant {
  bool always_rebuild = false;  // rebuild the neighbour lists every step
  bool sse2 = false;            // bond groups in two SSE2 registers, not one AVX register
};

BenchRun run_one(long particles, int threads, calibrate::ParticleOrder order, long steps,
                 Variant variant = {}) {
  omp_set_num_threads(threads);
  auto c = bench_config(particles, order);
  c.kernel.always_rebuild = variant.always_rebuild;
  c.kernel.avx_bonds = !variant.sse2;
  const auto t0 = std::chrono::steady_clock::now();
  calibrate::LabResult result;
  auto scene = calibrate::make_lab_scene(c, 2, &result);
  auto& sim = *scene.simulation;
  sim.step();  // neighbour lists and time step
  const double speed = kBenchStrain * scene.length / (static_cast<double>(steps) * sim.time_step());
  for (int k : {scene.lower, scene.upper}) sim.wall(k).velocity = 0.5 * speed * sim.wall(k).normal;
  const double probe_rate = compute_probe_rate(threads);
  const auto before = sim.pass_seconds();
  const auto t1 = std::chrono::steady_clock::now();
  sim.run(steps);
  const auto t2 = std::chrono::steady_clock::now();
  BenchRun r;
  r.particles = static_cast<long>(sim.particles().size());
  r.bonds = sim.intact_bond_count();
  r.contacts_touching = sim.touching_contacts();
  r.steps = steps;
  r.threads = threads;
  r.order = order;
  r.variant = variant.always_rebuild ? "rebuild every step" : variant.sse2 ? "SSE2 bonds" : "";
  r.probe_rate = probe_rate;
  r.seconds = std::chrono::duration<double>(t2 - t1).count();
  r.setup_seconds = std::chrono::duration<double>(t1 - t0).count();
  r.memory_bytes = static_cast<double>(sim.memory_bytes());
  const auto& after = sim.pass_seconds();
  // Field by field: PassSeconds grew a tools pass once, and a positional initialiser had
  // silently moved the integrate time into it.
  r.passes.rebuild = after.rebuild - before.rebuild;
  r.passes.bonds = after.bonds - before.bonds;
  r.passes.contacts = after.contacts - before.contacts;
  r.passes.gather = after.gather - before.gather;
  r.passes.walls = after.walls - before.walls;
  r.passes.tools = after.tools - before.tools;
  r.passes.integrate = after.integrate - before.integrate;
  for (const auto& x : sim.particles().position) r.checksum += x.sum();
  return r;
}

// STREAM triad a = b + s c over arrays far larger than the caches: the sustainable bandwidth
// a memory-bound kernel can reach [B/s].
double triad_bandwidth(int threads) {
  omp_set_num_threads(threads);
  const long n = 1L << 24;  // 3 x 128 MiB
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  double best = 0.0;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
    for (long k = 0; k < n; ++k) a[k] = b[k] + 3.0 * c[k];
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, 3.0 * sizeof(double) * static_cast<double>(n) / s);
  }
  if (a[n / 2] != 7.0) std::fputs("bench: triad check failed\n", stderr);
  return best;
}

std::vector<long> parse_list(const std::string& text, const char* flag) {
  std::vector<long> values;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v <= 0)
      throw io::InputError(std::string("command line: ") + flag + " '" + text +
                           "' must be a comma-separated list of positive integers");
    values.push_back(v);
  }
  return values;
}

void emit_run(YAML::Emitter& y, const BenchRun& r) {
  const double ps = static_cast<double>(r.particles) * static_cast<double>(r.steps);
  y << YAML::Flow << YAML::BeginMap;
  y << YAML::Key << "particles" << YAML::Value << r.particles;
  y << YAML::Key << "bonds" << YAML::Value << r.bonds;
  y << YAML::Key << "threads" << YAML::Value << r.threads;
  y << YAML::Key << "order" << YAML::Value << order_name(r.order);
  if (!r.variant.empty()) y << YAML::Key << "variant" << YAML::Value << r.variant;
  y << YAML::Key << "steps" << YAML::Value << r.steps;
  y << YAML::Key << "seconds" << YAML::Value << r.seconds;
  y << YAML::Key << "particle_steps_per_second" << YAML::Value << ps / r.seconds;
  y << YAML::Key << "bond_steps_per_second" << YAML::Value
    << static_cast<double>(r.bonds) * static_cast<double>(r.steps) / r.seconds;
  y << YAML::Key << "bytes_per_particle" << YAML::Value
    << r.memory_bytes / static_cast<double>(r.particles);
  y << YAML::Key << "pass_ns_per_particle_step" << YAML::Value << YAML::BeginMap;
  const std::pair<const char*, double> passes[] = {
      {"rebuild", r.passes.rebuild}, {"bonds", r.passes.bonds}, {"contacts", r.passes.contacts},
      {"gather", r.passes.gather},   {"walls", r.passes.walls}, {"integrate", r.passes.integrate}};
  for (const auto& [name, s] : passes) y << YAML::Key << name << YAML::Value << 1e9 * s / ps;
  y << YAML::EndMap;
  y << YAML::Key << "compute_probe_sqrt_per_second" << YAML::Value << r.probe_rate;
  y << YAML::Key << "checksum" << YAML::Value << r.checksum;
  y << YAML::EndMap;
}

}  // namespace

int run_kernel_bench(const CommandLine& cl) {
  const auto sizes =
      parse_list(cl.bench_sizes.empty() ? "5000,20000,100000" : cl.bench_sizes, "--sizes");
  const auto threads = parse_list(cl.bench_threads.empty() ? "1,2" : cl.bench_threads, "--threads");
  const long steps = cl.bench_steps > 0 ? cl.bench_steps : 2000;
  std::vector<BenchRun> runs;
  std::printf("%9s %9s %7s %8s %9s %12s %12s %8s  %s\n", "particles", "bonds", "threads", "order",
              "seconds", "p-steps/s", "bond-steps/s", "B/part",
              "ns per particle-step: "
              "bonds contacts gather walls integrate rebuild");
  auto print = [](const BenchRun& r) {
    const double ps = static_cast<double>(r.particles) * static_cast<double>(r.steps);
    auto ns = [&](double s) { return 1e9 * s / ps; };
    std::printf("%9ld %9ld %7d %8s %9.2f %12.3g %12.3g %8.0f  %.1f %.1f %.1f %.1f %.1f %.1f %s\n",
                r.particles, r.bonds, r.threads, order_name(r.order), r.seconds, ps / r.seconds,
                static_cast<double>(r.bonds) * r.steps / r.seconds,
                r.memory_bytes / static_cast<double>(r.particles), ns(r.passes.bonds),
                ns(r.passes.contacts), ns(r.passes.gather), ns(r.passes.walls),
                ns(r.passes.integrate), ns(r.passes.rebuild), r.variant.c_str());
    std::fflush(stdout);
  };
  for (long n : sizes) {
    // Each order on every thread count; another order sums in another order, so the
    // thread counts are compared within one order.
    auto time_on_each_thread_count = [&](calibrate::ParticleOrder order) {
      const std::size_t first = runs.size();
      for (long t : threads) {
        runs.push_back(run_one(n, static_cast<int>(t), order, steps));
        print(runs.back());
        if (runs.back().checksum != runs[first].checksum)
          std::printf("bench: WARNING: %ld threads changed the result\n", t);
      }
      for (std::size_t k = first + 1; k < runs.size(); ++k)
        std::printf(
            "bench: %ld spheres, %d threads over %d: kernel %.2fx, compute probe %.2fx "
            "(kernel/probe %.2f)\n",
            runs[k].particles, runs[k].threads, runs[first].threads,
            runs[first].seconds / runs[k].seconds, runs[k].probe_rate / runs[first].probe_rate,
            runs[first].seconds / runs[k].seconds / (runs[k].probe_rate / runs[first].probe_rate));
      return first;
    };
    const std::size_t first = time_on_each_thread_count(calibrate::ParticleOrder::kCellSlabs);
    if (cl.bench_morton) time_on_each_thread_count(calibrate::ParticleOrder::kMorton);
    if (cl.bench_shuffled) {
      runs.push_back(run_one(n, static_cast<int>(threads.front()),
                             calibrate::ParticleOrder::kShuffled, steps));
      print(runs.back());
    }
    if (cl.bench_skips) {  // what skipping the neighbour search while nothing moves saves
      runs.push_back(run_one(n, static_cast<int>(threads.front()),
                             calibrate::ParticleOrder::kCellSlabs, steps,
                             {.always_rebuild = true}));
      print(runs.back());
      if (runs.back().checksum != runs[first].checksum)
        std::printf("bench: WARNING: rebuilding every step changed the result\n");
    }
    if (cl.bench_sse2) {  // the same groups of four bonds in SSE2 instead of AVX
      runs.push_back(run_one(n, static_cast<int>(threads.front()),
                             calibrate::ParticleOrder::kCellSlabs, steps, {.sse2 = true}));
      print(runs.back());
      if (runs.back().checksum != runs[first].checksum)
        std::printf("bench: WARNING: SSE2 bond groups changed the result\n");
      std::printf("bench: %ld spheres, AVX bond groups over SSE2: kernel %.2fx\n",
                  runs[first].particles, runs.back().seconds / runs[first].seconds);
    }
  }
  std::vector<std::pair<long, double>> bandwidth;
  for (long t : threads) {
    bandwidth.emplace_back(t, triad_bandwidth(static_cast<int>(t)));
    std::printf("bench: memory bandwidth (STREAM triad) %ld thread(s): %.1f GB/s\n", t,
                bandwidth.back().second / 1e9);
  }
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "kernel_bench" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : runs) emit_run(y, r);
  y << YAML::EndSeq << YAML::Key << "triad_bandwidth_bytes_per_second" << YAML::Value << YAML::Flow
    << YAML::BeginMap;
  for (const auto& [t, b] : bandwidth) y << YAML::Key << t << YAML::Value << b;
  y << YAML::EndMap << YAML::Key << "steps" << YAML::Value << steps << YAML::EndMap;
  const std::string out = cl.output.empty() ? "results/kernel_bench.yaml" : cl.output;
  if (const auto dir = std::filesystem::path(out).parent_path(); !dir.empty())
    std::filesystem::create_directories(dir);
  io::write_file_atomically(out, std::string(y.c_str()) + "\n");
  std::printf("bench: results in %s\n", out.c_str());
  return 0;
}

}  // namespace rockdem::app
