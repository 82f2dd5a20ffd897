#include "cutting/cut_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cutting/cut_scene.hpp"
#include "io/checkpoint_file.hpp"
#include "io/errors.hpp"
#include "io/mesh_snapshot.hpp"
#include "io/particle_snapshot.hpp"
#include "io/progress.hpp"

namespace rockdem::cutting {
namespace {

using kernel::Vec3;

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Held spheres (the block's fixed layers, swept debris) never move, so the bonds and contacts
// among them keep their force: asleep, they cost nothing, and the result is the same to the
// bit (the kernel skips only pairs whose two ends are asleep; tests/test_cut.cpp).
std::vector<unsigned char> awake_unless_held(const kernel::Simulation& sim) {
  const auto& fixed = sim.particles().fixed;
  std::vector<unsigned char> awake(fixed.size());
  for (std::size_t a = 0; a < fixed.size(); ++a) awake[a] = !fixed[a];
  return awake;
}

// Spheres within `distance` of the part of the tool that reaches down into the block, less
// the held ones.
std::vector<unsigned char> awake_near_tool(const kernel::Simulation& sim, const kernel::Tool& t,
                                           double surface, double distance) {
  Eigen::AlignedBox3d box;
  for (const Vec3& v : t.vertices)
    if (v.z() < surface + distance) box.extend(v);
  const auto& p = sim.particles();
  std::vector<unsigned char> awake(p.size(), 0);
  if (box.isEmpty()) return awake;
  for (std::size_t a = 0; a < p.size(); ++a)
    awake[a] = !p.fixed[a] && box.exteriorDistance(p.position[a]) < distance;
  return awake;
}

struct StatsAccumulator {
  Vec3 sum = Vec3::Zero(), sum2 = Vec3::Zero(), peak = Vec3::Zero();
  long n = 0;
  void add(const Vec3& f) {
    sum += f;
    sum2 += f.cwiseProduct(f);
    peak = peak.cwiseMax(f);
    ++n;
  }
  ForceStats stats() const {
    ForceStats s;
    s.steps = n;
    if (n == 0) return s;
    s.mean = sum / n;
    s.std = (sum2 / n - s.mean.cwiseProduct(s.mean)).cwiseMax(0.0).cwiseSqrt();
    s.peak = peak;
    return s;
  }
};

std::string snapshot_stem(const std::string& base, long index) {
  return base + "_" + std::to_string(index);
}

std::vector<std::string> snapshot_files(const std::string& base, long index) {
  const std::string name = std::filesystem::path(snapshot_stem(base, index)).filename().string();
  return {name + "_particles.xdmf", name + "_tool.xdmf"};
}

void write_snapshot(const std::string& base, long index, const kernel::Simulation& sim,
                    const std::vector<Vec3>& start, const kernel::Tool& tool) {
  const std::string stem = snapshot_stem(base, index);
  io::SnapshotFields fields;
  const auto& p = sim.particles();
  fields.displacement.resize(p.size());
  for (std::size_t a = 0; a < p.size(); ++a) fields.displacement[a] = p.position[a] - start[a];
  fields.broken_bonds.assign(p.size(), 0);
  for (const auto& b : sim.breaks()) {
    ++fields.broken_bonds[b.i];
    ++fields.broken_bonds[b.j];
  }
  io::write_particle_snapshot(stem + "_particles", p, fields, sim.time());
  io::write_mesh_snapshot(stem + "_tool", tool.vertices, tool.mesh, sim.time());
}

// Where the pass loop stands and what it has measured: with the kernel's state, all a
// checkpoint needs to continue the run as if it had never stopped.
struct RunState {
  long pass = 0, step = 0, done = 0;  // pass, step within it, steps of all passes so far
  std::vector<long> pass_steps;
  long total_steps = 0;
  // Steps between force samples and between snapshots, fixed when the run starts: the step
  // counts are recounted whenever the time step changes (recount_remaining_steps), and a
  // resumed run must keep the intervals it began with (it did not until stop 47, which no
  // test saw while the element bound kept the step constant).
  long sample_every = 1, snapshot_every = 0;
  bool pass_open = false;        // the pass's starting values below are set
  double pass_start_time = 0.0;  // the simulation's time when the pass opened [s]
  double work_before = 0.0;
  long broken_before = 0;
  StatsAccumulator steady;
  Vec3 moment_sum = Vec3::Zero();
  double awake_sum = 0.0;
  long awake_samples = 0;
  double detached_before = 0.0;
  std::vector<double> snapshot_times;
  std::vector<ForceSample> samples;
  std::vector<PassResult> passes;
  double earlier_wall_seconds = 0.0;  // spent by the invocations before a restart
  std::string input_hash;
};

void visit_samples(kernel::StateVisitor& v, std::vector<ForceSample>& samples) {
  std::vector<long> pass, touching, broken;
  std::vector<double> time, travel, asleep;
  std::vector<Vec3> mean, max, moment;
  for (const auto& s : samples) {
    pass.push_back(s.pass), touching.push_back(s.touching), broken.push_back(s.broken);
    time.push_back(s.time), travel.push_back(s.travel), asleep.push_back(s.asleep);
    mean.push_back(s.mean), max.push_back(s.max), moment.push_back(s.moment);
  }
  v.array("pass", pass), v.array("touching", touching), v.array("broken", broken);
  v.array("time", time), v.array("travel", travel), v.array("asleep", asleep);
  v.array("mean", mean), v.array("max", max), v.array("moment", moment);
  if (!v.loading()) return;
  const std::size_t n = pass.size();
  for (std::size_t m : {touching.size(), broken.size(), time.size(), travel.size(), asleep.size(),
                        mean.size(), max.size(), moment.size()})
    if (m != n) throw kernel::StateMismatch("force-sample arrays of different lengths");
  samples.assign(n, {});
  for (std::size_t k = 0; k < n; ++k) {
    auto& s = samples[k];
    s.pass = static_cast<int>(pass[k]), s.touching = static_cast<int>(touching[k]);
    s.broken = static_cast<int>(broken[k]), s.time = time[k], s.travel = travel[k];
    s.asleep = asleep[k], s.mean = mean[k], s.max = max[k], s.moment = moment[k];
  }
}

void visit_passes(kernel::StateVisitor& v, std::vector<PassResult>& passes) {
  long n = static_cast<long>(passes.size());
  v.value("count", n);
  if (v.loading()) {
    if (n < 0 || n > 100000) throw kernel::StateMismatch("implausible number of passes");
    passes.assign(n, {});
  }
  for (long k = 0; k < n; ++k)
    v.group("pass_" + std::to_string(k), [&] {
      PassResult& p = passes[k];
      v.value("y", p.y), v.value("travel", p.travel), v.value("work", p.work);
      v.value("broken", p.broken), v.value("detached_volume", p.detached_volume);
      v.value("steady_mean", p.steady.mean), v.value("steady_std", p.steady.std);
      v.value("steady_peak", p.steady.peak), v.value("steady_steps", p.steady.steps);
      v.value("steady_moment", p.steady_moment);
    });
}

void visit_run(kernel::StateVisitor& v, RunState& s) {
  v.text("input_hash", s.input_hash);
  v.value("pass", s.pass), v.value("step", s.step), v.value("done", s.done);
  v.array("pass_steps", s.pass_steps), v.value("total_steps", s.total_steps);
  v.value("sample_every", s.sample_every), v.value("snapshot_every", s.snapshot_every);
  v.value("pass_open", s.pass_open), v.value("work_before", s.work_before);
  v.value("pass_start_time", s.pass_start_time);
  v.value("broken_before", s.broken_before);
  v.value("steady_sum", s.steady.sum), v.value("steady_sum2", s.steady.sum2);
  v.value("steady_peak", s.steady.peak), v.value("steady_n", s.steady.n);
  v.value("moment_sum", s.moment_sum), v.value("awake_sum", s.awake_sum);
  v.value("awake_samples", s.awake_samples), v.value("detached_before", s.detached_before);
  v.array("snapshot_times", s.snapshot_times);
  v.value("wall_seconds", s.earlier_wall_seconds);
  v.group("samples", [&] { visit_samples(v, s.samples); });
  v.group("passes", [&] { visit_passes(v, s.passes); });
  if (v.loading() && (s.pass < 0 || s.pass >= static_cast<long>(s.pass_steps.size()) ||
                      s.step < 0 || s.step > s.pass_steps[s.pass]))
    throw kernel::StateMismatch("the run's position is outside its passes");
}

// Saves the run and the kernel together, atomically.
void save_checkpoint(const std::string& path, RunState& state, kernel::Simulation& sim) {
  io::write_checkpoint(path, [&](kernel::StateVisitor& v) {
    v.group("run", [&] { visit_run(v, state); });
    v.group("simulation", [&] { sim.visit_state(v); });
  });
}

// Reads the run part of a checkpoint and checks it belongs to these inputs.
RunState read_run_state(const CutConfig& c, const CutRunFiles& files) {
  RunState state;
  io::read_checkpoint(files.restart, [&](kernel::StateVisitor& v) {
    v.group("run", [&] { visit_run(v, state); });
  });
  if (state.input_hash != files.input_hash)
    throw io::InputError(files.restart + ": checkpoint was written for other inputs (hash " +
                         state.input_hash + "; this case's inputs hash to " + files.input_hash +
                         "): restart with the same case, parameter and tool files");
  if (state.pass_steps.size() != c.motion.tracks.size())
    throw io::InputError(files.restart + ": checkpoint has " +
                         std::to_string(state.pass_steps.size()) + " passes, this case " +
                         std::to_string(c.motion.tracks.size()));
  return state;
}

// The loop's state from a checkpoint, then the tool placed for its pass and the kernel's state
// over the freshly built scene.
RunState resume(const CutConfig& c, const CutRunFiles& files, CutScene& scene) {
  RunState state = read_run_state(c, files);
  start_pass(c, scene, static_cast<int>(state.pass));
  io::read_checkpoint(files.restart, [&](kernel::StateVisitor& v) {
    v.group("simulation", [&] { scene.simulation->visit_state(v); });
  });
  return state;
}

long pass_step_count(double duration, double dt) {
  return std::max(1L, std::lround(duration / dt));
}

// A fresh run: the first step builds the lists and the time step; pass lengths follow.
RunState start_fresh(const CutConfig& c, const CutRunFiles& files, CutScene& scene) {
  RunState state;
  state.input_hash = files.input_hash;
  kernel::Simulation& sim = *scene.simulation;
  sim.step();
  const double dt = sim.time_step();
  for (std::size_t k = 0; k < c.motion.tracks.size(); ++k) {
    if (k > 0) start_pass(c, scene, static_cast<int>(k));
    state.pass_steps.push_back(pass_step_count(scene.duration, dt));
    state.total_steps += state.pass_steps.back();
  }
  state.sample_every = std::max(1L, state.total_steps / c.output.samples);
  state.snapshot_every =
      c.output.snapshots > 0 ? std::max(1L, state.total_steps / c.output.snapshots) : 0;
  start_pass(c, scene, 0);
  return state;
}

// The kernel re-estimates the time step at every neighbour rebuild, and a tool stiffer than the
// bonds lowers it once spheres reach the tool. A pass's steps are counted at the step it opens
// with, so after a change the rest are counted again from the time the pass has left: the tool
// still travels the whole pass, to within half a step, instead of stopping short. A constant
// step changes nothing. `done` steps of the pass have run.
void recount_remaining_steps(RunState& st, long& pass_steps, long done, double time_left,
                             double dt) {
  const long recounted = done + std::max(0L, std::lround(time_left / dt));
  st.total_steps += recounted - pass_steps;
  pass_steps = recounted;
}

}  // namespace

void check_restart(const CutConfig& c, const CutRunFiles& files) { read_run_state(c, files); }

CutResult run_cut(const CutConfig& c, const CutRunFiles& files) {
  const auto setup_start = std::chrono::steady_clock::now();
  CutScene scene = make_cut_scene(c);
  kernel::Simulation& sim = *scene.simulation;
  CutResult r;
  r.particles = static_cast<int>(sim.particles().size());
  r.bonds = sim.bond_count();
  r.fixed = scene.fixed;
  r.anchored = sim.anchor_count();
  r.slit_pairs = scene.slit_pairs;
  r.tool_facets = static_cast<int>(sim.tool(scene.tool).mesh.facet_count());
  r.mean_radius = scene.mean_radius;
  r.solid_fraction = scene.solid_fraction;
  r.bulk_coordination = scene.block.report.bulk_coordination;
  r.held_layer = scene.held_layer;
  r.bottom_layer = scene.bottom_layer;
  const std::vector<unsigned char> held = scene.boundary_layers;  // what chips detach from
  const std::vector<Vec3> initial = sim.particles().position;
  r.restarted = !files.restart.empty();
  RunState st = r.restarted ? resume(c, files, scene) : start_fresh(c, files, scene);
  r.setup_seconds = seconds_since(setup_start);

  const auto run_start = std::chrono::steady_clock::now();
  auto last_checkpoint = run_start;
  const int passes = static_cast<int>(c.motion.tracks.size());
  const long every = st.sample_every;
  const long snapshot_every = st.snapshot_every;
  const bool snapshots = snapshot_every > 0 && !files.snapshot_base.empty();
  io::Progress progress("cut");
  for (int k = static_cast<int>(st.pass); k < passes; ++k) {
    if (k > st.pass) {
      // As on a linear cutting rig, the chips and debris of the passes so far are swept away
      // before the next one; left lying (or asleep in mid-air) they would be in the tool's path.
      sim.remove_from_play(detached_spheres(sim, held));
      start_pass(c, scene, k);
    }
    st.pass = k;
    kernel::Tool& tool = sim.tool(scene.tool);
    if (!st.pass_open) {
      st.pass_open = true;
      st.step = 0;
      st.work_before = tool.work;
      st.broken_before = static_cast<long>(sim.breaks().size());
      st.steady = {};
      st.moment_sum = Vec3::Zero();
      // Counted again at the step it opens with: start_fresh counted every pass at the first
      // step's, and a first pass gets the same count.
      st.pass_start_time = sim.time();
      const long counted = pass_step_count(scene.duration, sim.time_step());
      st.total_steps += counted - st.pass_steps[k];
      st.pass_steps[k] = counted;
    }
    long& n = st.pass_steps[k];
    // The step the rest of the pass is counted in; a checkpoint is written between steps, where
    // it equals the kernel's, so a resumed run starts from the kernel's.
    double counted_dt = sim.time_step();
    while (st.step < n) {
      sim.set_awake(c.sleep.enabled ? awake_near_tool(sim, tool, c.block.height, c.sleep.distance)
                                    : awake_unless_held(sim));
      st.awake_sum += 1.0 - static_cast<double>(sim.asleep_count()) / r.particles;
      ++st.awake_samples;
      ForceSample sample;
      sample.pass = k;
      const long chunk = std::min(every, n - st.step);
      long q = 0;
      for (; q < chunk && st.step < n; ++q, ++st.step, ++st.done) {
        sim.step();
        if (sim.time_step() != counted_dt) {
          counted_dt = sim.time_step();
          recount_remaining_steps(st, n, st.step + 1,
                                  scene.duration - (sim.time() - st.pass_start_time), counted_dt);
        }
        const ForceFrame f = force_frame(c, tool);
        const Vec3 on_tool = tool.reaction;
        const Vec3 components(-on_tool.dot(f.cutting), on_tool.dot(f.normal), on_tool.dot(f.side));
        sample.mean += components;
        sample.moment += tool.moment;
        sample.max = q == 0 ? components : sample.max.cwiseMax(components);
        const double fraction = static_cast<double>(st.step) / n;
        if (fraction >= c.motion.steady_from && fraction <= c.motion.steady_to) {
          st.steady.add(components);
          st.moment_sum += tool.moment;
        }
        if (snapshots && st.done % snapshot_every == 0) {
          write_snapshot(files.snapshot_base, st.snapshot_times.size(), sim, initial, tool);
          st.snapshot_times.push_back(sim.time());
        }
      }
      sim.check_energy_balance();
      sample.mean /= static_cast<double>(q);
      sample.moment /= static_cast<double>(q);
      sample.time = sim.time();
      sample.travel = c.motion.speed * (sim.time() - st.pass_start_time);
      sample.touching = tool.touching;
      sample.broken = static_cast<int>(sim.breaks().size());
      sample.asleep = static_cast<double>(sim.asleep_count()) / r.particles;
      st.samples.push_back(sample);
      char line[200];
      std::snprintf(line, sizeof line,
                    "pass %d/%d  travel %.1f mm  F_c %.3g kN  F_n %.3g kN  broken %d  "
                    "asleep %.0f %%  step %ld/%ld",
                    k + 1, passes, 1e3 * sample.travel, 1e-3 * sample.mean.x(),
                    1e-3 * sample.mean.y(), sample.broken, 100.0 * sample.asleep, st.done,
                    st.total_steps);
      progress.update(line);
      const bool by_count =
          c.output.checkpoint_samples > 0 && st.samples.size() % c.output.checkpoint_samples == 0;
      const bool by_clock = c.output.checkpoint_interval > 0.0 &&
                            seconds_since(last_checkpoint) >= c.output.checkpoint_interval;
      if (!files.checkpoint.empty() && st.step < n && (by_count || by_clock)) {
        st.earlier_wall_seconds += seconds_since(last_checkpoint);
        last_checkpoint = std::chrono::steady_clock::now();
        save_checkpoint(files.checkpoint, st, sim);
        ++r.checkpoints;
      }
    }
    PassResult pass;
    pass.y = c.motion.tracks[k];
    pass.travel = scene.travel;
    pass.steady = st.steady.stats();
    if (pass.steady.steps > 0) pass.steady_moment = st.moment_sum / pass.steady.steps;
    pass.work = tool.work - st.work_before;
    pass.broken = static_cast<int>(sim.breaks().size() - st.broken_before);
    const double detached = find_chips(sim, held, r.solid_fraction).detached_volume;
    pass.detached_volume = detached - st.detached_before;
    st.detached_before = detached;
    st.passes.push_back(pass);
    st.pass_open = false;
  }
  if (!files.snapshot_base.empty() && c.output.snapshots > 0) {
    write_snapshot(files.snapshot_base, st.snapshot_times.size(), sim, initial,
                   sim.tool(scene.tool));
    st.snapshot_times.push_back(sim.time());
  }
  progress.finish();
  for (std::size_t k = 0; k < st.snapshot_times.size(); ++k)
    r.snapshots.push_back({st.snapshot_times[k], snapshot_files(files.snapshot_base, k)});
  r.samples = std::move(st.samples);
  r.passes = std::move(st.passes);
  r.wall_seconds = st.earlier_wall_seconds + seconds_since(last_checkpoint);
  r.steps = sim.steps();
  r.dt = sim.time_step();
  r.dt_critical = sim.critical_time_step();
  r.energy = sim.energy();
  r.escaped = sim.escaped_count();
  r.swept = sim.removed_count();
  for (const auto& b : sim.breaks())
    (b.type == kernel::BondFailure::kTensile ? r.tensile : r.shear)++;
  r.chips = find_chips(sim, held, r.solid_fraction);
  r.damage = measure_damage_zone(sim.breaks(), c.motion.tracks, c.block, scene.held_layer,
                                 scene.bottom_layer);
  r.mean_awake_fraction = st.awake_samples ? st.awake_sum / st.awake_samples : 1.0;
  r.pass_seconds = sim.pass_seconds();
  r.spectral = sim.spectral_record();
  r.loop_seconds = seconds_since(run_start);
  const double work = sim.tool(scene.tool).work;
  r.deepest_tool_overlap = sim.tool(scene.tool).deepest_overlap;
  r.specific_energy = r.chips.detached_volume > 0.0 ? work / r.chips.detached_volume : 0.0;
  return r;
}

}  // namespace rockdem::cutting
