#include "cutting/cut_report.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "calibrate/lab_report.hpp"
#include "cutting/analytical.hpp"
#include "io/atomic_file.hpp"
#include "io/mesh_snapshot.hpp"
#include "io/plot.hpp"

namespace rockdem::cutting {
namespace {

namespace fs = std::filesystem;

std::string stem_of(const std::string& result_path) {
  return (fs::path(result_path).parent_path() / fs::path(result_path).stem()).string();
}

void write_forces_csv(const std::string& path, const CutResult& r) {
  std::ostringstream s;
  s.precision(8);
  s << "pass,time_s,travel_m,F_cutting_N,F_normal_N,F_side_N,max_cutting_N,max_normal_N,"
       "max_side_N,touching,broken_bonds,asleep_fraction,M_x_Nm,M_y_Nm,M_z_Nm\n";
  for (const auto& x : r.samples)
    s << x.pass << ',' << x.time << ',' << x.travel << ',' << x.mean.x() << ',' << x.mean.y() << ','
      << x.mean.z() << ',' << x.max.x() << ',' << x.max.y() << ',' << x.max.z() << ',' << x.touching
      << ',' << x.broken << ',' << x.asleep << ',' << x.moment.x() << ',' << x.moment.y() << ','
      << x.moment.z() << '\n';
  io::write_file_atomically(path, s.str());
}

void write_chips_csv(const std::string& path, const ChipReport& chips) {
  std::ostringstream s;
  s.precision(8);
  s << "chip,particles,mass_kg,equivalent_diameter_m,x_m,y_m,z_m\n";
  for (std::size_t k = 0; k < chips.chips.size(); ++k) {
    const auto& c = chips.chips[k];
    s << k << ',' << c.particles << ',' << c.mass << ',' << c.equivalent_diameter << ','
      << c.centroid.x() << ',' << c.centroid.y() << ',' << c.centroid.z() << '\n';
  }
  io::write_file_atomically(path, s.str());
}

// Cumulative mass passing against chip size (a sieve curve), debris at the size of one sphere.
void write_size_distribution(const std::string& path, const ChipReport& chips,
                             double sphere_diameter) {
  std::vector<std::pair<double, double>> sizes;
  for (const auto& c : chips.chips) sizes.push_back({c.equivalent_diameter, c.mass});
  std::sort(sizes.begin(), sizes.end());
  const double debris_mass = chips.detached_mass - [&] {
    double m = 0;
    for (const auto& c : chips.chips) m += c.mass;
    return m;
  }();
  std::ostringstream s;
  s.precision(8);
  s << "size_m,mass_passing_fraction\n";
  double passing = debris_mass;
  if (chips.detached_mass <= 0.0) return io::write_file_atomically(path, s.str());
  s << sphere_diameter << ',' << passing / chips.detached_mass << '\n';
  for (const auto& [d, m] : sizes) {
    passing += m;
    s << d << ',' << passing / chips.detached_mass << '\n';
  }
  io::write_file_atomically(path, s.str());
}

void emit_vec(YAML::Emitter& y, const char* key, const kernel::Vec3& v, const char* unit) {
  y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "cutting"
    << YAML::Value << v.x() << YAML::Key << "normal" << YAML::Value << v.y() << YAML::Key << "side"
    << YAML::Value << v.z() << YAML::EndMap << YAML::Comment(unit);
}

void emit_damage_zone(YAML::Emitter& y, const DamageZone& d) {
  y << YAML::Key << "damage_zone" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "breaks" << YAML::Value << d.breaks;
  if (d.breaks > 0) {
    y << YAML::Key << "lateral_p95" << YAML::Value << d.lateral_p95
      << YAML::Comment("m from the nearest track, 95 % of the breaks within");
    y << YAML::Key << "lateral_max" << YAML::Value << d.lateral_max << YAML::Comment("m");
    y << YAML::Key << "depth_p95" << YAML::Value << d.depth_p95
      << YAML::Comment("m below the top surface");
    y << YAML::Key << "depth_max" << YAML::Value << d.depth_max << YAML::Comment("m");
    y << YAML::Key << "side_clearance" << YAML::Value << d.side_clearance
      << YAML::Comment("m from the outermost break to the side layer (free sides: the face)");
    y << YAML::Key << "bottom_clearance" << YAML::Value << d.bottom_clearance
      << YAML::Comment("m from the deepest break to the bottom layer");
  }
  y << YAML::EndMap;
}

}  // namespace

AnalyticalComparison analytical_forces(const CutConfig& c) {
  AnalyticalComparison a;
  if (!(c.rock.sigma_c > 0.0 && c.rock.sigma_t > 0.0)) return a;
  a.available = true;
  if (c.tool.kind == ToolKind::kPick) {
    a.evans =
        evans_cutting_force(c.rock.sigma_c, c.rock.sigma_t, c.motion.depth, c.tool.pick.cone_angle);
    a.goktan = goktan_cutting_force(c.rock.sigma_t, c.motion.depth, c.tool.pick.cone_angle,
                                    c.tool.friction);
  } else if (c.tool.kind == ToolKind::kDisc && c.motion.spacing > 0.0) {
    const auto f = csm_disc_forces(c.rock.sigma_c, c.rock.sigma_t, 0.5 * c.tool.disc.diameter,
                                   c.tool.disc.tip_width, c.motion.depth, c.motion.spacing);
    a.csm_normal = f.normal;
    a.csm_rolling = f.rolling;
    a.csm_spacing = c.motion.spacing;
  } else {
    a.available = false;
  }
  return a;
}

void write_cut_result(const std::string& result_path, const CutConfig& c, const CutResult& r,
                      const CutRunInfo& info) {
  const std::string stem = stem_of(result_path);
  auto name = [](const std::string& p) { return fs::path(p).filename().string(); };
  write_forces_csv(stem + "_forces.csv", r);
  write_chips_csv(stem + "_chips.csv", r.chips);
  write_size_distribution(stem + "_chip_sizes.csv", r.chips, 2.0 * r.mean_radius);
  if (c.output.plot) {
    io::PlotSpec p;
    p.csv_path = stem + "_forces.csv";
    p.png_path = stem + "_forces.png";
    p.title =
        "Force of the rock on the tool (means over " +
        std::to_string(r.samples.empty() ? 0 : r.steps / static_cast<long>(r.samples.size())) +
        " steps)";
    p.x_label = "tip travel (mm), passes one after the other";
    p.y_label = "force (kN)";
    p.x_scale = 1e3;
    p.y_scale = 1e-3;
    // One continuous axis over the passes: travel plus pass x (longest travel).
    double longest = 0;
    for (const auto& pass : r.passes) longest = std::max(longest, pass.travel);
    const std::string shift = "(1000*($3 + $1*" + std::to_string(longest) + "))";
    p.series = {{3, 4, "cutting", false, shift, "($4/1000)"},
                {3, 5, "normal", false, shift, "($5/1000)"},
                {3, 6, "side", false, shift, "($6/1000)"}};
    io::plot_csv(p);
    io::PlotSpec q;
    q.csv_path = stem + "_chip_sizes.csv";
    q.png_path = stem + "_chip_sizes.png";
    q.title = "Chip size distribution (detached rock, by mass)";
    q.x_label = "volume-equivalent chip diameter (mm)";
    q.y_label = "mass passing (-)";
    q.x_scale = 1e3;
    q.series = {{1, 2, "cumulative mass passing", false, "", "", true}};
    io::plot_csv(q);
  }
  if (!r.snapshots.empty()) io::write_xdmf_series(stem + "_snapshots.xdmf", r.snapshots);

  YAML::Emitter y;
  y.SetDoublePrecision(8);
  y << YAML::BeginMap;
  y << YAML::Key << "test" << YAML::Value << "cut";
  y << YAML::Key << "config" << YAML::Value << info.config_file;
  const char* tool = c.tool.kind == ToolKind::kPick   ? "pick"
                     : c.tool.kind == ToolKind::kDisc ? "disc"
                                                      : "stl";
  const char* motion = c.motion.kind == MotionKind::kLinear ? "linear"
                       : c.motion.kind == MotionKind::kDrum ? "drum"
                                                            : "rolling";
  y << YAML::Key << "tool" << YAML::Value << tool << YAML::Key << "motion" << YAML::Value << motion;
  y << YAML::Key << "depth" << YAML::Value << c.motion.depth << YAML::Comment("m");
  y << YAML::Key << "speed" << YAML::Value << c.motion.speed << YAML::Comment("m/s");
  const PassResult& last = r.passes.back();
  y << YAML::Key << "forces" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "window" << YAML::Value << YAML::Flow << YAML::BeginSeq << c.motion.steady_from
    << c.motion.steady_to << YAML::EndSeq
    << YAML::Comment("fractions of the last pass's travel the statistics cover");
  emit_vec(y, "mean", last.steady.mean, "N, force of the rock on the tool");
  emit_vec(y, "std", last.steady.std, "N, step to step");
  emit_vec(y, "peak", last.steady.peak, "N, largest single step");
  y << YAML::Key << "steps" << YAML::Value << last.steady.steps;
  y << YAML::Key << "moment" << YAML::Value << YAML::Flow << YAML::BeginSeq
    << last.steady_moment.x() << last.steady_moment.y() << last.steady_moment.z() << YAML::EndSeq
    << YAML::Comment("N m, mean moment of the rock on the tool about its pivot, world x y z");
  y << YAML::EndMap;
  y << YAML::Key << "passes" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : r.passes) {
    y << YAML::BeginMap << YAML::Key << "y" << YAML::Value << p.y << YAML::Key << "travel"
      << YAML::Value << p.travel;
    emit_vec(y, "mean", p.steady.mean, "N");
    emit_vec(y, "peak", p.steady.peak, "N");
    y << YAML::Key << "work" << YAML::Value << p.work << YAML::Comment("J");
    y << YAML::Key << "broken_bonds" << YAML::Value << p.broken;
    y << YAML::Key << "detached_volume" << YAML::Value << p.detached_volume << YAML::Comment("m^3");
    y << YAML::Key << "specific_energy" << YAML::Value
      << (p.detached_volume > 0 ? p.work / p.detached_volume : 0.0) << YAML::Comment("J/m^3");
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  const AnalyticalComparison a = analytical_forces(c);
  if (a.available) {
    y << YAML::Key << "analytical" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "sigma_c" << YAML::Value << c.rock.sigma_c << YAML::Key << "sigma_t"
      << YAML::Value << c.rock.sigma_t
      << YAML::Comment("Pa, the calibrated specimens' verified means");
    if (c.tool.kind == ToolKind::kPick) {
      y << YAML::Key << "evans_cutting" << YAML::Value << a.evans << YAML::Comment("N");
      y << YAML::Key << "goktan_cutting" << YAML::Value << a.goktan << YAML::Comment("N");
      y << YAML::Key << "dem_over_evans" << YAML::Value << last.steady.mean.x() / a.evans;
      y << YAML::Key << "dem_over_goktan" << YAML::Value << last.steady.mean.x() / a.goktan;
    } else {
      y << YAML::Key << "csm_spacing" << YAML::Value << a.csm_spacing << YAML::Comment("m");
      y << YAML::Key << "csm_normal" << YAML::Value << a.csm_normal << YAML::Comment("N");
      y << YAML::Key << "csm_rolling" << YAML::Value << a.csm_rolling << YAML::Comment("N");
      y << YAML::Key << "dem_over_csm_normal" << YAML::Value << last.steady.mean.y() / a.csm_normal;
      y << YAML::Key << "dem_over_csm_rolling" << YAML::Value
        << last.steady.mean.x() / a.csm_rolling;
    }
    y << YAML::EndMap;
  }
  y << YAML::Key << "specific_energy" << YAML::Value << r.specific_energy
    << YAML::Comment("J/m^3: tool work / detached rock volume, all passes");
  y << YAML::Key << "tool_contact" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "stiffness" << YAML::Value << c.tool.stiffness << YAML::Key << "deepest_overlap"
    << YAML::Value << r.deepest_tool_overlap << YAML::Key << "overlap_limit" << YAML::Value
    << c.tool.overlap_limit << YAML::EndMap
    << YAML::Comment("N/m; overlaps as fractions of a sphere radius, the whole run");
  y << YAML::Key << "broken_bonds" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "tensile" << YAML::Value << r.tensile << YAML::Key << "shear" << YAML::Value << r.shear
    << YAML::EndMap;
  emit_damage_zone(y, r.damage);
  // Chip size classes by particle count: 2-3, 4-7, 8-15, ...
  std::map<int, int> classes;
  for (const auto& chip : r.chips.chips)
    classes[static_cast<int>(std::floor(std::log2(chip.particles)))]++;
  y << YAML::Key << "chips" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "count" << YAML::Value << r.chips.chips.size();
  y << YAML::Key << "largest_particles" << YAML::Value
    << (r.chips.chips.empty() ? 0 : r.chips.chips.front().particles);
  y << YAML::Key << "largest_equivalent_diameter" << YAML::Value
    << (r.chips.chips.empty() ? 0.0 : r.chips.chips.front().equivalent_diameter)
    << YAML::Comment("m");
  y << YAML::Key << "debris_particles" << YAML::Value << r.chips.debris;
  y << YAML::Key << "detached_mass" << YAML::Value << r.chips.detached_mass << YAML::Comment("kg");
  y << YAML::Key << "detached_volume" << YAML::Value << r.chips.detached_volume
    << YAML::Comment("m^3 of rock");
  y << YAML::Key << "by_particles" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [k, n] : classes)
    y << YAML::Key << (std::to_string(1 << k) + "-" + std::to_string((2 << k) - 1)) << YAML::Value
      << n;
  y << YAML::EndMap << YAML::EndMap;
  const auto& e = r.energy;
  y << YAML::Key << "energy" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "boundary_work" << YAML::Value << e.boundary_work << YAML::Key << "kinetic" << YAML::Value
    << e.kinetic << YAML::Key << "bonds" << YAML::Value << e.bond_elastic << YAML::Key << "contacts"
    << YAML::Value << e.contact_elastic << YAML::Key << "damping" << YAML::Value << e.damping
    << YAML::Key << "friction" << YAML::Value << e.friction << YAML::Key << "broken_bonds"
    << YAML::Value << e.broken << YAML::Key << "frozen" << YAML::Value << e.frozen() << YAML::Key
    << "frozen_asleep" << YAML::Value << e.asleep << YAML::Key << "frozen_escaped" << YAML::Value
    << e.escaped << YAML::Key << "frozen_swept" << YAML::Value << e.swept << YAML::Key
    << "boundary_springs" << YAML::Value << e.boundary_elastic << YAML::Key << "balance_error"
    << YAML::Value << e.balance_error() << YAML::EndMap << YAML::Comment("J");
  y << YAML::Key << "block" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "particles" << YAML::Value << r.particles << YAML::Key << "bonds" << YAML::Value << r.bonds
    << YAML::Key << "bond_gap" << YAML::Value << c.rock.bond_gap << YAML::Key << "slit_fraction"
    << YAML::Value << c.rock.slit_fraction << YAML::Key << "slit_pairs" << YAML::Value
    << r.slit_pairs << YAML::Key << "boundary" << YAML::Value
    << (c.block.boundary == BlockBoundary::kHeld ? "held" : "absorbing") << YAML::Key << "held"
    << YAML::Value << r.fixed << YAML::Key << "anchored" << YAML::Value << r.anchored << YAML::Key
    << "held_layer" << YAML::Value << r.held_layer << YAML::Key << "bottom_layer" << YAML::Value
    << r.bottom_layer << YAML::Key << "mean_radius" << YAML::Value << r.mean_radius << YAML::Key
    << "solid_fraction" << YAML::Value << r.solid_fraction << YAML::Key << "bulk_coordination"
    << YAML::Value << r.bulk_coordination << YAML::Key << "size" << YAML::Value << YAML::Flow
    << YAML::BeginSeq << c.block.length << c.block.width << c.block.height << YAML::EndSeq
    << YAML::EndMap;
  const auto& m = c.rock.material;
  y << YAML::Key << "material" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "k_n"
    << YAML::Value << m.k_n << YAML::Key << "k_T" << YAML::Value << m.k_T << YAML::Key << "R_n"
    << YAML::Value << m.R_n << YAML::Key << "R_T" << YAML::Value << m.R_T << YAML::Key << "friction"
    << YAML::Value << m.friction << YAML::Key << "rolling_friction" << YAML::Value
    << m.rolling_friction << YAML::Key << "density" << YAML::Value << m.density;
  if (m.flat_joint_elements > 0)
    y << YAML::Key << "flat_joint_elements" << YAML::Value << m.flat_joint_elements << YAML::Key
      << "flat_joint_radius" << YAML::Value << m.flat_joint_radius;
  y << YAML::EndMap
    << YAML::Comment("SI; rescaled from the parameter file's radius by Huang's scaling");
  y << YAML::Key << "params" << YAML::Value << c.rock.params_file;
  y << YAML::Key << "cost" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "steps"
    << YAML::Value << r.steps << YAML::Key << "dt" << YAML::Value << r.dt << YAML::Key
    << "dt_critical" << YAML::Value << r.dt_critical << YAML::Key << "wall_seconds" << YAML::Value
    << r.wall_seconds << YAML::Key << "setup_seconds" << YAML::Value << r.setup_seconds << YAML::Key
    << "particle_steps_per_second" << YAML::Value
    << (r.wall_seconds > 0 ? r.particles * static_cast<double>(r.steps) / r.wall_seconds : 0.0)
    << YAML::Key << "mean_awake_fraction" << YAML::Value << r.mean_awake_fraction << YAML::Key
    << "threads" << YAML::Value << info.threads << YAML::Key << "spectral_estimates" << YAML::Value
    << r.spectral.estimates << YAML::Key << "spectral_ratio" << YAML::Value << YAML::Flow
    << YAML::BeginSeq << r.spectral.ratio_min << r.spectral.ratio_max << YAML::EndSeq
    << YAML::EndMap;
  const auto& t = r.pass_seconds;
  y << YAML::Key << "pass_seconds" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [key, value] : {std::pair{"rebuild", t.rebuild},
                                   {"bonds", t.bonds},
                                   {"contacts", t.contacts},
                                   {"gather", t.gather},
                                   {"walls", t.walls},
                                   {"tools", t.tools},
                                   {"integrate", t.integrate},
                                   {"outside_kernel", r.loop_seconds - t.total()}})
    y << YAML::Key << key << YAML::Value << value;
  y << YAML::EndMap << YAML::Comment("wall time per kernel pass, this invocation");
  y << YAML::Key << "escaped_particles" << YAML::Value << r.escaped;
  y << YAML::Key << "swept_particles" << YAML::Value << r.swept
    << YAML::Comment("chips and debris swept away between passes");
  y << YAML::Key << "files" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "forces_csv" << YAML::Value << name(stem + "_forces.csv");
  if (c.output.plot) y << YAML::Key << "forces_png" << YAML::Value << name(stem + "_forces.png");
  y << YAML::Key << "chips_csv" << YAML::Value << name(stem + "_chips.csv");
  y << YAML::Key << "chip_sizes_csv" << YAML::Value << name(stem + "_chip_sizes.csv");
  if (!r.snapshots.empty())
    y << YAML::Key << "snapshots_xdmf" << YAML::Value << name(stem + "_snapshots.xdmf");
  y << YAML::EndMap;
  calibrate::emit_provenance(y, info.command_line, info.inputs);
  y << YAML::EndMap;
  io::write_file_atomically(result_path, std::string(y.c_str()) + "\n");
}

std::string summarize_cut(const CutConfig& c, const CutResult& r) {
  std::ostringstream s;
  s.precision(4);
  const auto& f = r.passes.back().steady;
  s << "cut: mean forces (steady part of the last pass): cutting " << f.mean.x() / 1e3
    << " kN, normal " << f.mean.y() / 1e3 << " kN, side " << f.mean.z() / 1e3 << " kN; peaks "
    << f.peak.x() / 1e3 << " / " << f.peak.y() / 1e3 << " / " << f.peak.z() / 1e3 << " kN\n";
  const AnalyticalComparison a = analytical_forces(c);
  if (a.available && c.tool.kind == ToolKind::kPick)
    s << "cut: Evans F_C = " << a.evans / 1e3 << " kN, Goktan F_C = " << a.goktan / 1e3 << " kN\n";
  if (a.available && c.tool.kind == ToolKind::kDisc)
    s << "cut: CSM (S = " << a.csm_spacing * 1e3 << " mm) F_n = " << a.csm_normal / 1e3
      << " kN, F_r = " << a.csm_rolling / 1e3 << " kN\n";
  s << "cut: specific energy " << r.specific_energy / 1e6 << " MJ/m^3, " << r.chips.chips.size()
    << " chips (largest " << (r.chips.chips.empty() ? 0 : r.chips.chips.front().particles)
    << " spheres), " << r.tensile + r.shear << " broken bonds; deepest sphere in the tool "
    << 100.0 * r.deepest_tool_overlap << " % of its radius (limit " << 100.0 * c.tool.overlap_limit
    << " %)\n";
  if (r.damage.breaks > 0)
    s << "cut: damage within " << r.damage.lateral_max * 1e3 << " mm of the track and "
      << r.damage.depth_max * 1e3 << " mm deep; " << r.damage.side_clearance * 1e3
      << " mm short of the side boundary, " << r.damage.bottom_clearance * 1e3
      << " mm of the bottom layer\n";
  s << "cut: " << r.particles << " particles, " << r.steps << " steps, " << r.wall_seconds
    << " s, awake " << 100.0 * r.mean_awake_fraction << " % on average";
  return s.str();
}

}  // namespace rockdem::cutting
