#include "app/stability_sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "calibrate/lab_config.hpp"
#include "calibrate/lab_scene.hpp"
#include "io/atomic_file.hpp"
#include "io/config_node.hpp"

namespace rockdem::app {
namespace {

struct Case {
  std::string family;  // "time_step", "impact", "overlap"
  double factor = 0.9, kt_ratio = 0.4, radius_ratio = 1.5, damping = 0.7;
  kernel::TimeStepEstimate estimate = kernel::TimeStepEstimate::kElement;
  double speed = 0.0;    // impact: platen speed [m/s]
  double overlap = 0.0;  // overlap: radii inflated by this fraction, no bonds [-]
};

struct Outcome {
  bool stable = true;
  double balance_error = 0.0, dt = 0.0, dt_critical = 0.0;
  long steps = 0;
  std::string stopped;  // the kernel's message, if it stopped the run
};

constexpr long kSteps = 4000;

calibrate::LabConfig small_cylinder(const Case& k) {
  std::ostringstream y;
  y << "material: {k_n: 5.4e6 N/m, k_T: " << k.kt_ratio * 5.4e6
    << " N/m, R_n: 86 N, R_T: 86 N, friction: 0.5, density: 2500 kg/m^3}\n"
    << "specimen: {shape: cylinder, diameter: 8 mm, height: 16 mm, radius: 0.5 mm, "
    << "radius_ratio: " << k.radius_ratio << ", seed: 3}\n"
    << "loading: {strain_rate: 10}\ndamping: {local: " << k.damping << "}\n"
    << "output: {snapshot: false, plot: false}\n";
  auto c = calibrate::read_lab_config(io::ConfigNode(YAML::Load(y.str()), "<stability>", ""),
                                      calibrate::LabTest::kUcs);
  c.kernel.time_step_safety = k.factor;  // beyond the config's (0, 2]: this is the study
  c.kernel.estimate = k.estimate;
  return c;
}

// kSteps steps with the lab tests' energy check; unstable if the kernel stops the run or the
// energy balance is off by more than 5 %.
Outcome run_steps(kernel::Simulation& sim) {
  Outcome o;
  try {
    for (long n = 0; n < kSteps; n += 200) {
      sim.run(200);
      sim.check_energy_balance();
    }
  } catch (const kernel::InstabilityError& e) {
    o.stable = false;
    o.stopped = e.what();
  }
  o.balance_error = sim.energy().balance_error();
  o.dt = sim.time_step();
  o.dt_critical = sim.critical_time_step();
  o.steps = sim.steps();
  if (o.stable && std::abs(o.balance_error) > 0.05) o.stable = false;
  return o;
}

// Platens close at the case's speed (the lab rate, or an impact) for kSteps steps.
Outcome run_loaded(const Case& k) {
  const auto c = small_cylinder(k);
  calibrate::LabResult result;
  auto scene = calibrate::make_lab_scene(c, 2, &result);
  auto& sim = *scene.simulation;
  const double speed = k.speed > 0.0 ? k.speed : c.loading.strain_rate * scene.length;
  for (int w : {scene.lower, scene.upper}) sim.wall(w).velocity = 0.5 * speed * sim.wall(w).normal;
  return run_steps(sim);
}

// The same packing without bonds or walls, every radius inflated: the overlaps push the
// spheres apart, and the stored elastic energy must come out as motion and damping.
Outcome run_overlapping(const Case& k) {
  const auto c = small_cylinder(k);
  const auto specimen = calibrate::build_specimen(c.specimen, "<stability>");
  kernel::Particles p;
  for (std::size_t i = 0; i < specimen.packing.size(); ++i)
    p.add(specimen.packing.position[i], specimen.packing.radius[i] * (1.0 + k.overlap),
          c.material.density);
  auto options = calibrate::kernel_options(c);
  options.skin = 0.0;  // the kernel default, 0.3 r_min (the config holds it as a fraction)
  // Unconfined, the packing bursts apart (1 % overlap already throws spheres at ~20 m/s):
  // the box is wide enough that none leaves it, so the energy balance can be read.
  options.domain = Eigen::AlignedBox3d(kernel::Vec3::Constant(-10.0), kernel::Vec3::Constant(10.0));
  kernel::Simulation sim(std::move(p), options);
  return run_steps(sim);
}

std::vector<Case> plan() {
  std::vector<Case> cases;
  using kernel::TimeStepEstimate;
  for (auto estimate : {TimeStepEstimate::kElement, TimeStepEstimate::kSpectral})
    for (double damping : {0.0, 0.7})
      for (double kt : {0.01, 0.1, 1.0})
        for (double rr : {1.5, 5.0})
          for (double f : {0.1, 0.5, 0.9, 0.95, 1.0, 1.05, 1.1, 1.25, 1.5, 2.0, 3.0})
            cases.push_back({"time_step", f, kt, rr, damping, estimate});
  for (double speed : {1.0, 10.0, 100.0, 1000.0}) {
    Case k{"impact"};
    k.speed = speed;
    cases.push_back(k);
  }
  for (double overlap : {0.01, 0.05, 0.2}) {
    Case k{"overlap"};
    k.overlap = overlap;
    cases.push_back(k);
  }
  return cases;
}

std::string csv_field(std::string text) {
  for (char& ch : text)
    if (ch == '"' || ch == '\n') ch = '\'';
  return '"' + text + '"';
}

}  // namespace

int run_stability_sweep(const CommandLine& cl) {
  std::ostringstream csv;
  csv << "family,estimate,factor,kt_ratio,radius_ratio,damping,speed,overlap,stable,steps,dt,"
         "dt_critical,balance_error,stopped_by\n";
  std::printf("%-9s %-8s %6s %6s %5s %5s %7s %7s %6s %9s  %s\n", "family", "estimate", "dt/est",
              "kT/kn", "r1:r2", "alpha", "speed", "overlap", "stable", "energy", "stopped by");
  for (const auto& k : plan()) {
    const Outcome o = k.family == "overlap" ? run_overlapping(k) : run_loaded(k);
    const char* estimate = kernel::time_step_estimate_name(k.estimate);
    csv << k.family << ',' << estimate << ',' << k.factor << ',' << k.kt_ratio << ','
        << k.radius_ratio << ',' << k.damping << ',' << k.speed << ',' << k.overlap << ','
        << (o.stable ? 1 : 0) << ',' << o.steps << ',' << o.dt << ',' << o.dt_critical << ','
        << o.balance_error << ',' << csv_field(o.stopped) << '\n';
    std::printf("%-9s %-8s %6.2f %6.2f %5.1f %5.1f %7.0f %7.2f %6s %9.2e  %.90s\n",
                k.family.c_str(), estimate, k.factor, k.kt_ratio, k.radius_ratio, k.damping,
                k.speed, k.overlap, o.stable ? "yes" : "NO", o.balance_error, o.stopped.c_str());
    std::fflush(stdout);
  }
  const std::string out = cl.output.empty() ? "results/stability.csv" : cl.output;
  if (const auto dir = std::filesystem::path(out).parent_path(); !dir.empty())
    std::filesystem::create_directories(dir);
  io::write_file_atomically(out, csv.str());
  std::printf("stability: results in %s\n", out.c_str());
  return 0;
}

}  // namespace rockdem::app
