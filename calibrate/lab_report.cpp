#include "calibrate/lab_report.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "calibrate/flat_disc.hpp"
#include "io/atomic_file.hpp"
#include "io/content_hash.hpp"
#include "io/particle_snapshot.hpp"
#include "io/plot.hpp"
#include "io/timestamp.hpp"
#include "rockdem_commit.hpp"  // generated at build time

namespace rockdem::calibrate {
namespace {

namespace fs = std::filesystem;

std::string stem_of(const std::string& path) {
  fs::path p(path);
  return (p.parent_path() / p.stem()).string();
}

std::string curve_csv(const LabResult& r) {
  std::ostringstream s;
  s.precision(10);
  s << "time_s,platen_strain,axial_strain,lateral_strain,stress_Pa,force_N,tensile_breaks,shear_"
       "breaks\n";
  for (const auto& c : r.curve)
    s << c.time << ',' << c.platen_strain << ',' << c.axial_strain << ',' << c.lateral_strain << ','
      << c.stress << ',' << c.force << ',' << c.tensile_breaks << ',' << c.shear_breaks << '\n';
  return s.str();
}

std::string breaks_csv(const LabResult& r) {
  std::ostringstream s;
  s.precision(10);
  s << "time_s,x_m,y_m,z_m,type,i,j\n";
  for (const auto& b : r.breaks)
    s << b.time << ',' << b.position[0] << ',' << b.position[1] << ',' << b.position[2] << ','
      << (b.type == kernel::BondFailure::kTensile ? "tensile" : "shear") << ',' << b.i << ',' << b.j
      << '\n';
  return s.str();
}

io::SnapshotFields fields_for(const LabResult& r, const kernel::Particles& p, double time) {
  io::SnapshotFields f;
  f.broken_bonds.assign(p.size(), 0);
  for (const auto& b : r.breaks)
    if (b.time <= time) ++f.broken_bonds[b.i], ++f.broken_bonds[b.j];
  f.displacement.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    f.displacement[i] = p.position[i] - r.initial_position[i];
  return f;
}

io::PlotSeries line(int x, int y, const char* title, bool right_axis = false) {
  io::PlotSeries s;
  s.x_column = x;
  s.y_column = y;
  s.title = title;
  s.right_axis = right_axis;
  return s;
}

io::PlotSeries points(const char* title, std::string x, std::string y) {
  io::PlotSeries s = line(0, 0, title);
  s.x_expression = std::move(x);
  s.y_expression = std::move(y);
  s.points = true;
  return s;
}

void plot_curves(const std::string& stem, const LabResult& r) {
  const bool ucs = r.test != LabTest::kBrazilian;  // the triaxial curve is drawn like the UCS's
  io::PlotSpec spec;
  spec.csv_path = stem + "_curve.csv";
  spec.png_path = stem + "_curve.png";
  if (ucs) {
    const bool triaxial = r.test == LabTest::kTriaxial;
    std::ostringstream confinement;
    confinement << "Triaxial: deviator stress against strain at sigma_3 = " << r.sigma_3 / 1e6
                << " MPa";
    spec.title = triaxial ? confinement.str()
                          : "UCS: axial stress against strain (gauge strains from particles)";
    spec.x_label = "strain [%]";
    spec.y_label = triaxial ? "deviator stress sigma_1 - sigma_3 [MPa]" : "axial stress [MPa]";
    spec.y2_label = "broken bonds";
    spec.x_scale = 100.0;
    spec.y_scale = 1e-6;
    spec.series = {line(3, 5, "axial strain (gauge)"), line(4, 5, "lateral strain (gauge)"),
                   line(2, 5, "platen strain"), line(2, 7, "tensile breaks vs platen strain", true),
                   line(2, 8, "shear breaks vs platen strain", true)};
  } else {
    spec.title = "Brazilian: platen force against time";
    spec.x_label = "time [ms]";
    spec.y_label = "platen force [kN]";
    spec.y2_label = "broken bonds";
    spec.x_scale = 1e3;
    spec.y_scale = 1e-3;
    spec.series = {line(1, 6, "force"), line(1, 7, "tensile breaks", true),
                   line(1, 8, "shear breaks", true)};
  }
  io::plot_csv(spec);
  if (!ucs) {
    // Where bonds broke before and after the peak, seen along the disc axis.
    io::PlotSpec m;
    m.csv_path = stem + "_breaks.csv";
    m.png_path = stem + "_breaks.png";
    m.title = "Brazilian: bond breaks seen along the disc axis (platens at top and bottom)";
    m.x_label = "x [mm]";
    m.y_label = "y [mm]";
    m.equal_axes = true;
    const std::string half = std::to_string(0.55e3 * r.container.diameter);
    m.x_range = m.y_range = "-" + half + ":" + half;
    std::ostringstream tp;
    tp.precision(12);
    tp << r.curve[r.peak_index].time;
    const std::string before = "($1 <= " + tp.str() + " ? $3*1e3 : 1/0)";
    const std::string after = "($1 > " + tp.str() + " ? $3*1e3 : 1/0)";
    m.series = {points("after the peak", "($2*1e3)", after),
                points("before the peak", "($2*1e3)", before)};
    io::plot_csv(m);
    io::PlotSpec d = spec;
    d.png_path = stem + "_force_displacement.png";
    d.title = "Brazilian: platen force against platen closure";
    d.x_label = "closure / D [%]";
    d.x_scale = 100.0;
    d.series = {line(2, 6, "force")};
    io::plot_csv(d);
  }
}

}  // namespace

void write_lab_result(const std::string& result_path, const LabConfig& config, const LabResult& r,
                      const RunInfo& info) {
  const std::string stem = stem_of(result_path);
  const bool ucs = r.test == LabTest::kUcs;
  const bool brazilian = r.test == LabTest::kBrazilian;
  io::write_file_atomically(stem + "_curve.csv", curve_csv(r));
  io::write_file_atomically(stem + "_breaks.csv", breaks_csv(r));
  if (config.output.plot) plot_curves(stem, r);
  if (config.output.snapshot) {
    if (r.peak_state.size())
      io::write_particle_snapshot(stem + "_peak", r.peak_state,
                                  fields_for(r, r.peak_state, r.curve[r.peak_index].time),
                                  r.curve[r.peak_index].time);
    io::write_particle_snapshot(stem + "_final", r.final_state,
                                fields_for(r, r.final_state, r.curve.back().time),
                                r.curve.back().time);
  }

  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::BeginMap;
  y << YAML::Key << "test" << YAML::Value << lab_test_name(r.test);
  y << YAML::Key << "config" << YAML::Value << info.config_file;
  if (r.test == LabTest::kTriaxial) {
    y << YAML::Key << "sigma_1" << YAML::Value << r.sigma_1 << YAML::Comment("Pa, peak axial");
    y << YAML::Key << "sigma_3" << YAML::Value << r.sigma_3 << YAML::Comment("Pa, confining");
    y << YAML::Key << "peak_deviator" << YAML::Value << r.sigma_1 - r.sigma_3
      << YAML::Comment("Pa");
    y << YAML::Key << "lateral_stress_at_peak" << YAML::Value << r.lateral_stress_at_peak
      << YAML::Comment("Pa, the side walls' mean: how well the servos held sigma_3");
    y << YAML::Key << "loaded_section" << YAML::Value << r.loaded_section
      << YAML::Comment("m^2, between the side walls after the isotropic stage");
    y << YAML::Key << "consolidation" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "steps" << YAML::Value << r.consolidation_steps << YAML::Key << "platen_strain"
      << YAML::Value << r.consolidation_strain << YAML::EndMap;
  }
  if (!brazilian) {
    y << YAML::Key << "E" << YAML::Value << r.E << YAML::Comment("Pa, gauge strain");
    y << YAML::Key << "nu" << YAML::Value << r.nu;
    if (ucs) y << YAML::Key << "sigma_c" << YAML::Value << r.sigma_c << YAML::Comment("Pa");
    y << YAML::Key << "E_platen" << YAML::Value << r.E_platen << YAML::Comment("Pa, platen strain");
    y << YAML::Key << "fit" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "stress_window" << YAML::Value << YAML::Flow << YAML::BeginSeq << config.loading.fit_low
      << config.loading.fit_high << YAML::EndSeq << YAML::Key << "samples" << YAML::Value
      << (r.fit_last - r.fit_first) << YAML::EndMap;
  } else {
    y << YAML::Key << "sigma_t" << YAML::Value << r.sigma_t
      << YAML::Comment(
             "Pa, k 2F/(pi D t), k = " + std::to_string(flat_disc_factor(r.container.flat_angle)) +
             " for the flats (Wang et al. 2004)");
    y << YAML::Key << "centre_split" << YAML::Value << r.centre_split
      << YAML::Comment(r.centre_split ? "the failure started at the disc's centre"
                                      : "NOT a tensile strength: the failure started away from "
                                        "the centre (crushing under the flats or an off-centre "
                                        "crack)");
    y << YAML::Key << "first_breaks_radius" << YAML::Value << r.first_breaks_radius
      << YAML::Comment("mean rho/R of the first pre-peak breaks; uniform = 0.67");
    y << YAML::Key << "first_breaks_central_fraction" << YAML::Value
      << r.first_breaks_central_fraction
      << YAML::Comment("share of those within R/2; uniform = 0.25");
    y << YAML::Key << "prepeak_breaks_central_fraction" << YAML::Value
      << r.prepeak_breaks_central_fraction << YAML::Comment("share within R/2; uniform = 0.25");
    if (config.specimen.notch_length > 0.0) {
      y << YAML::Key << "notch_length" << YAML::Value << config.specimen.notch_length
        << YAML::Comment("m, 2a");
      y << YAML::Key << "notch_bonds" << YAML::Value << r.notch_bonds;
      y << YAML::Key << "fracture_toughness" << YAML::Value << r.fracture_toughness
        << YAML::Comment("Pa m^0.5, F sqrt(a) / (sqrt(pi) R t), small-notch limit");
    }
  }
  y << YAML::Key << "peak_force" << YAML::Value << r.peak_force << YAML::Comment("N");
  y << YAML::Key << "peak_strain" << YAML::Value << r.peak_strain;
  y << YAML::Key << "particles" << YAML::Value << r.particles;
  y << YAML::Key << "bonds" << YAML::Value << r.bonds;
  if (r.slit_bonds > 0) y << YAML::Key << "slit_bonds" << YAML::Value << r.slit_bonds;
  y << YAML::Key << "coordination_number" << YAML::Value << r.coordination;
  y << YAML::Key << "broken_bonds" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "tensile" << YAML::Value << r.curve.back().tensile_breaks << YAML::Key << "shear"
    << YAML::Value << r.curve.back().shear_breaks << YAML::EndMap;
  y << YAML::Key << "steps" << YAML::Value << r.steps;
  y << YAML::Key << "dt" << YAML::Value << r.dt << YAML::Comment("s");
  y << YAML::Key << "dt_critical" << YAML::Value << r.dt_critical << YAML::Comment("s");
  y << YAML::Key << "wall_seconds" << YAML::Value << r.wall_seconds;
  y << YAML::Key << "setup_seconds" << YAML::Value << r.setup_seconds;
  y << YAML::Key << "particle_steps_per_second" << YAML::Value
    << (r.wall_seconds > 0 ? r.particles * static_cast<double>(r.steps) / r.wall_seconds : 0.0);
  y << YAML::Key << "neighbour_rebuilds" << YAML::Value << r.rebuilds;
  y << YAML::Key << "stop_reason" << YAML::Value << r.stop_reason;
  const auto& e = r.energy;
  y << YAML::Key << "energy" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "boundary_work" << YAML::Value << e.boundary_work << YAML::Key << "initial" << YAML::Value
    << e.initial << YAML::Key << "kinetic" << YAML::Value << e.kinetic << YAML::Key << "bonds"
    << YAML::Value << e.bond_elastic << YAML::Key << "contacts" << YAML::Value << e.contact_elastic
    << YAML::Key << "damping" << YAML::Value << e.damping << YAML::Key << "friction" << YAML::Value
    << e.friction << YAML::Key << "broken_bonds" << YAML::Value << e.broken << YAML::Key
    << "balance_error" << YAML::Value << e.balance_error() << YAML::EndMap
    << YAML::Comment("J; balance_error: (sum - work) / work");
  y << YAML::Key << "escaped_particles" << YAML::Value << r.escaped
    << YAML::Comment("fragments frozen after leaving the domain");
  y << YAML::Key << "threads" << YAML::Value << info.threads;
  y << YAML::Key << "specimen" << YAML::Value << YAML::BeginMap << YAML::Key << "shape"
    << YAML::Value << shape_name(r.container.shape) << YAML::Key << "diameter" << YAML::Value
    << r.container.diameter << YAML::Key << "width" << YAML::Value << r.container.width << YAML::Key
    << "height" << YAML::Value << r.container.height << YAML::Key << "mean_radius" << YAML::Value
    << r.mean_radius << YAML::Key << "seed" << YAML::Value << config.specimen.seed << YAML::Key
    << "porosity" << YAML::Value << r.packing.porosity << YAML::Key << "mean_overlap" << YAML::Value
    << r.packing.mean_overlap << YAML::Key << "max_overlap" << YAML::Value << r.packing.max_overlap
    << YAML::Key << "residual_stress" << YAML::Value << r.residual_stress
    << YAML::Comment("Pa, if the overlaps were unbonded; bonds are stress-free as made")
    << YAML::Key << "generation_seconds" << YAML::Value << r.packing.generation_seconds << YAML::Key
    << "from_cache" << YAML::Value << r.packing.from_cache;
  if (r.packing.bulk_spheres > 0)
    y << YAML::Key << "bulk_coordination" << YAML::Value << r.packing.bulk_coordination
      << YAML::Comment("neighbours per sphere within 0.1 x their mean radius, over the " +
                       std::to_string(r.packing.bulk_spheres) +
                       " spheres 5 mean radii or more from the walls");
  y << YAML::EndMap;
  y << YAML::Key << "damping" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "local"
    << YAML::Value << config.kernel.local_damping << YAML::Key << "viscous" << YAML::Value
    << config.kernel.viscous_damping << YAML::EndMap;
  y << YAML::Key << "strain_rate" << YAML::Value << config.loading.strain_rate
    << YAML::Comment("1/s");
  y << YAML::Key << "files" << YAML::Value << YAML::BeginMap;
  auto name = [](const std::string& p) { return fs::path(p).filename().string(); };
  y << YAML::Key << "curve_csv" << YAML::Value << name(stem + "_curve.csv");
  if (config.output.plot) y << YAML::Key << "curve_png" << YAML::Value << name(stem + "_curve.png");
  y << YAML::Key << "breaks_csv" << YAML::Value << name(stem + "_breaks.csv");
  if (config.output.plot && brazilian)
    y << YAML::Key << "breaks_png" << YAML::Value << name(stem + "_breaks.png");
  if (config.output.snapshot) {
    y << YAML::Key << "peak_xdmf" << YAML::Value << name(stem + "_peak.xdmf");
    y << YAML::Key << "final_xdmf" << YAML::Value << name(stem + "_final.xdmf");
  }
  y << YAML::EndMap;
  emit_provenance(y, info.command_line, info.inputs);
  y << YAML::EndMap;
  io::write_file_atomically(result_path, std::string(y.c_str()) + "\n");
}

void emit_input_hashes(YAML::Emitter& y, const std::string& command_line,
                       const std::vector<std::string>& inputs) {
  y << YAML::Key << "inputs" << YAML::Value << YAML::BeginMap;
  for (const auto& f : inputs) y << YAML::Key << f << YAML::Value << io::file_hash(f);
  y << YAML::EndMap;
  y << YAML::Key << "input_hash" << YAML::Value << io::inputs_hash(inputs, command_line)
    << YAML::Comment("FNV-1a 64 of the input files and the command line");
}

void emit_provenance(YAML::Emitter& y, const std::string& command_line,
                     const std::vector<std::string>& inputs) {
  y << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap << YAML::Key << "rockdem"
    << YAML::Value << ROCKDEM_VERSION << YAML::Key << "commit" << YAML::Value << ROCKDEM_COMMIT
    << YAML::Key << "date" << YAML::Value << io::utc_timestamp() << YAML::Key << "command"
    << YAML::Value << command_line;
  emit_input_hashes(y, command_line, inputs);
  y << YAML::EndMap;
}

std::string summarize(const LabResult& r) {
  std::ostringstream s;
  s.precision(4);
  if (r.test == LabTest::kUcs)
    s << "UCS: E = " << r.E / 1e9 << " GPa, nu = " << r.nu << ", sigma_c = " << r.sigma_c / 1e6
      << " MPa";
  else if (r.test == LabTest::kTriaxial)
    s << "Triaxial: sigma_1 = " << r.sigma_1 / 1e6 << " MPa at sigma_3 = " << r.sigma_3 / 1e6
      << " MPa (side walls at the peak: " << r.lateral_stress_at_peak / 1e6
      << " MPa), E = " << r.E / 1e9 << " GPa, nu = " << r.nu;
  else
    s << "Brazilian: sigma_t = " << r.sigma_t / 1e6
      << " MPa (first breaks at rho/R = " << r.first_breaks_radius << ")"
      << (r.centre_split ? ""
                         : "; the disc did not split from its centre (only " +
                               std::to_string(static_cast<int>(
                                   std::round(100.0 * r.prepeak_breaks_central_fraction))) +
                               " % of the pre-peak breaks within R/2): not a tensile strength");
  if (std::isfinite(r.fracture_toughness))
    s << ", K_I at the peak = " << r.fracture_toughness / 1e6 << " MPa m^0.5";
  s << "  [" << r.particles << " particles, " << r.bonds << " bonds, " << r.steps << " steps, "
    << r.wall_seconds << " s, "
    << (r.wall_seconds > 0 ? r.particles * static_cast<double>(r.steps) / r.wall_seconds : 0.0) /
           1e6
    << "e6 particle-steps/s]";
  return s.str();
}

}  // namespace rockdem::calibrate
