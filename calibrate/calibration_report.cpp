#include "calibrate/calibration_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <utility>
#include <vector>

#include "calibrate/hoek_brown.hpp"
#include "calibrate/verification_noise.hpp"
#include "io/atomic_file.hpp"
#include "io/plot.hpp"

namespace rockdem::calibrate {
namespace {

namespace fs = std::filesystem;

std::string line(const char* fmt, auto... args) {
  char buffer[600];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

// CSV of the probes (points) and of each fitted curve sampled finely (lines), one file per
// panel: columns x, probe value (or empty), curve value.
std::string panel_csv(const CalibrationOutcome& o, bool elastic, int column, double lo, double hi) {
  std::ostringstream csv;
  csv << "x,probe,curve\n";
  for (const auto& p : o.probes) {
    const bool is_elastic = p.kind == ProbeKind::kElastic;
    if (is_elastic != elastic) continue;
    const double x = elastic ? p.point.stiffness_ratio : p.point.strength_ratio;
    const double v = column == 0   ? p.mean.poisson
                     : column == 1 ? p.mean.modulus
                     : column == 2 ? p.mean.compressive
                                   : p.mean.tensile;
    csv << line("%.8g,%.8g,\n", x, v);
  }
  for (int k = 0; k <= 200; ++k) {
    const double x = lo * std::pow(hi / lo, k / 200.0);
    const double v = column == 0   ? o.poisson(x)
                     : column == 1 ? o.modulus(x)
                     : column == 2 ? o.compressive(x)
                                   : o.tensile(x);
    csv << line("%.8g,,%.8g\n", x, v);
  }
  return csv.str();
}

void plot_panel(const std::string& stem, const char* name, const std::string& csv,
                const char* x_label, const char* y_label) {
  const std::string csv_path = stem + "_" + name + ".csv";
  io::write_file_atomically(csv_path, csv);
  io::PlotSpec spec;
  spec.csv_path = csv_path;
  spec.png_path = stem + "_" + name + ".png";
  spec.title = y_label;
  spec.x_label = x_label;
  spec.y_label = y_label;
  io::PlotSeries probes;
  probes.x_column = 1;
  probes.y_column = 2;
  probes.title = "DEM probes (mean over fitting packings)";
  probes.points = true;
  io::PlotSeries curve = probes;
  curve.y_column = 3;
  curve.title = "fitted curve (Ceres)";
  curve.points = false;
  spec.series = {probes, curve};
  io::plot_csv(spec);
}

std::string relative(const std::string& path, const std::string& base) {
  return fs::relative(path, fs::path(base).parent_path().empty() ? fs::path(".")
                                                                 : fs::path(base).parent_path())
      .string();
}

// A Markdown image of a verification test's curve, or a note when the PNG is not on disk.
std::string curve_link(const char* title, const std::string& png, const std::string& report_path,
                       int* missing) {
  if (fs::exists(png)) return line(" ![%s](%s)", title, relative(png, report_path).c_str());
  ++*missing;
  return line(" (%s: no curve)", title);
}

// Each verified error against the standard error of the fit's and the verification's packings.
std::string noise_table(const CalibrationTarget& g, const AchievedNoise& n) {
  if (!n.E.estimated) return "";
  std::ostringstream md;
  md << line(
      "**Verification noise** (docs/calibration.md, \"Verification noise\"): each error "
      "against its standard error from the packings' scatter, %d fitting and %d verification "
      "packings; \"to resolve\" is the number of each for two standard errors within the "
      "tolerance.\n\n",
      n.E.fit_packings, n.E.verify_packings);
  md << "| property | scatter per packing | standard error | error / standard error | "
        "to resolve |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& [key, name, c, tol, relative] : noise_rows(g, n)) {
    const double unit = relative ? 100.0 : 1.0;
    const char* fmt = relative ? "| %s | %.2f %% | %.2f %% | %+.1f | %d%s |\n"
                               : "| %s | %.4f | %.4f | %+.1f | %d%s |\n";
    md << line(fmt, name, unit * c->scatter, unit * c->std_error, c->z(), c->packings_needed,
               c->resolves(tol) ? "" : " (not resolved)");
  }
  md << "\n";
  return md.str();
}

}  // namespace

void write_calibration_report(const std::string& report_path, const CalibrationTarget& g,
                              const CalibrationOptions& opt, const CalibrationOutcome& o,
                              const std::string& params_path) {
  const std::string stem =
      (fs::path(report_path).parent_path() / fs::path(report_path).stem()).string();
  const double s_lo = opt.stiffness_ratio_min, s_hi = opt.stiffness_ratio_max;
  // A q fixed by the target still shows the probes' q range (the first two are at 1 and 3).
  const double q_lo = std::min(opt.strength_ratio_min, 1.0);
  const double q_hi = std::max(opt.strength_ratio_max, 8.0);
  plot_panel(stem, "poisson", panel_csv(o, true, 0, s_lo, s_hi), "k_T / k_n",
             "nu (elastic probes)");
  plot_panel(stem, "modulus", panel_csv(o, true, 1, s_lo, s_hi), "k_T / k_n",
             "E r / k_n (elastic probes)");
  plot_panel(stem, "compressive", panel_csv(o, false, 2, q_lo, q_hi), "R_T / R_n",
             "sigma_c r^2 / R_n");
  plot_panel(stem, "tensile", panel_csv(o, false, 3, q_lo, q_hi), "R_T / R_n", "sigma_t r^2 / R_n");
  auto png = [&](const char* name) { return relative(stem + "_" + name + ".png", report_path); };

  std::ostringstream md;
  md << "# Calibration of " << g.rock << ": " << status_name(o.status) << "\n\n";
  md << "Parameters: `" << relative(params_path, report_path) << "` (from `" << g.source
     << "`). Particle radius " << line("%.4g mm", opt.setup.radius * 1e3) << ", "
     << line("%.3g", opt.setup.resolution) << " particles across the "
     << line("%.4g mm", opt.setup.diameter() * 1e3)
     << " specimens (UCS cylinder H/D = 2, Brazilian disc t/D = 0.5).\n\n";
  md << "| property | target | achieved (verification mean ± std) | error | tolerance |\n";
  md << "| --- | --- | --- | --- | --- |\n";
  const Achieved& a = o.verified;
  md << line("| E | %.0f MPa | %.0f ± %.0f MPa | %+.2f %% | %.1f %% |\n", g.E / 1e6, a.E.mean / 1e6,
             a.E.std / 1e6, 100 * o.error_E, 100 * g.tolerance.E);
  md << line("| ν | %.3f | %.4f ± %.4f | %+.4f | %.3f |\n", g.nu, a.nu.mean, a.nu.std, o.error_nu,
             g.tolerance.nu);
  md << line("| σc | %.1f MPa | %.1f ± %.1f MPa | %+.2f %% | %.1f %% |\n", g.sigma_c / 1e6,
             a.sigma_c.mean / 1e6, a.sigma_c.std / 1e6, 100 * o.error_sigma_c,
             100 * g.tolerance.sigma_c);
  md << line("| σt | %.1f MPa | %.1f ± %.1f MPa | %+.2f %% | %.1f %% |\n", g.sigma_t / 1e6,
             a.sigma_t.mean / 1e6, a.sigma_t.std / 1e6, 100 * o.error_sigma_t,
             100 * g.tolerance.sigma_t);
  if (g.triaxial.active())
    md << line(
        "| σ1 at σ3 = %.3g MPa (prism) | %.1f MPa | %.1f ± %.1f MPa | %+.2f %% | %.1f %% |\n",
        g.triaxial.sigma_3 / 1e6, g.triaxial.sigma_1 / 1e6, a.sigma_1.mean / 1e6,
        a.sigma_1.std / 1e6, 100 * o.error_sigma_1, 100 * g.tolerance.sigma_1);
  md << "\n";
  if (!a.elastic.seeds.empty())
    md << line(
        "E and ν are over %zu verification packings (%zu fitting): the full tests' values "
        "carried to elastic-only tests on those packings (E × %.4f, ν %+.4f from the full to the "
        "elastic tests on the %d shared packings; docs/calibration.md, \"Elastic packings\"), "
        "strained to %.3g %%, 0.4 × the fit's own σc/E. The strengths are the full tests' on %d "
        "packings.\n\n",
        a.elastic.seeds.size(), o.fitted.elastic.seeds.size(), a.elastic.modulus_factor,
        a.elastic.poisson_offset, a.sigma_c.n, 100.0 * o.elastic_packing_strain, a.sigma_c.n);
  md << noise_table(g, achieved_noise(g, o.fitted, o.verified));
  if (g.triaxial.active())
    md << line(
        "The verified means give Hoek–Brown m = %.3g (intact, from σc and σ1), against "
        "%.3g for the target's σc and σ1. The triaxial prisms are the UCS cylinder's "
        "diameter wide and its height tall, confined by servo walls "
        "(docs/laboratory.md, \"Triaxial\").\n\n",
        hoek_brown_m(a.sigma_c.mean, g.triaxial.sigma_3, a.sigma_1.mean),
        hoek_brown_m(g.sigma_c, g.triaxial.sigma_3, g.triaxial.sigma_1));
  md << line(
      "Micro-parameters: k_n = %.4g N/m, k_T = %.4g N/m (k_T/k_n = %.4f), R_n = %.4g N, "
      "R_T = %.4g N (R_T/R_n = %.3f), friction %.2f, rolling resistance %.2f.\n\n",
      o.micro.k_n, o.micro.k_T, o.point.stiffness_ratio, o.micro.R_n, o.micro.R_T,
      o.point.strength_ratio, o.micro.friction, opt.setup.rolling_friction);
  if (!o.unmet.empty()) {
    md << "**Unreachable with this contact model and these fixed options.** The parameters above "
          "are the closest point (weighted least squares of the relative errors). Unmet:\n\n";
    for (const auto& u : o.unmet) md << "- " << u << "\n";
    md << "\nModel option: " << o.suggestion << ".\n\n";
    if (!o.undetermined.empty()) md << "**Near-tie.** " << o.undetermined << ".\n\n";
  }
  const int discs = opt.setup.discs_per_packing;
  std::string each = discs > 1 ? line("UCS + %d Brazilian discs each, σt their mean", discs)
                               : "UCS + Brazilian each";
  if (g.triaxial.active())
    each += line(", and a prism confined at %.3g MPa", g.triaxial.sigma_3 / 1e6);
  md << line(
      "Cost: %d elastic probes, %d strength probes and %d verification runs (%s): %d laboratory "
      "tests, %.0f s of DEM time summed over the tests (%d of them simulated by the last "
      "invocation, %d runs read back from its journal).\n\n",
      o.elastic_runs, o.strength_runs, o.verify_runs, each.c_str(), o.laboratory_tests,
      o.dem_seconds, o.simulated_tests, o.journaled);
  md << "## Dimensionless response: DEM probes and fitted curves\n\n";
  md << "Elastic probes (small strain, unbreakable bonds) give ν and E·r/k_n against k_T/k_n; "
        "the full tests' values are offset from them by "
     << line("Δν = %+.4f and a factor %.4f on E", o.poisson_offset, o.modulus_factor)
     << ". Strength probes (UCS and Brazilian to just past the peak) give the strengths "
        "against R_T/R_n.";
  const int all = static_cast<int>(opt.fit_seeds.size());
  if (opt.screening_packings > 0 && opt.screening_packings < all)
    md << line(
        " The elastic probes and the first two strength probes ran on the first %d of the %d "
        "fitting packings (screening); every later strength probe ran on all %d, and the "
        "screening probes' strengths are scaled by the all-packing over screening-packing "
        "ratio those probes measured: %.4f for σc, %.4f for σt.",
        opt.screening_packings, all, all, o.screening_factor_c, o.screening_factor_t);
  md << "\n\n";
  md << "| ![ν](" << png("poisson") << ") | ![E](" << png("modulus") << ") |\n| --- | --- |\n";
  md << "| ![σc](" << png("compressive") << ") | ![σt](" << png("tensile") << ") |\n\n";
  md << "| probe | round | packings | k_T/k_n | R_T/R_n | E r/k_n | ν | σc r²/R_n | σt r²/R_n |\n";
  md << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& p : o.probes)
    md << line("| %s | %d | %d | %.4f | %.3f | %.4f | %.4f | %s | %s |\n",
               p.kind == ProbeKind::kElastic ? "elastic" : "strength", p.round, p.packings,
               p.point.stiffness_ratio, p.point.strength_ratio, p.mean.modulus, p.mean.poisson,
               p.kind == ProbeKind::kElastic ? "–" : line("%.4f", p.mean.compressive).c_str(),
               p.kind == ProbeKind::kElastic ? "–" : line("%.4f", p.mean.tensile).c_str());
  md << "\n## Verification tests (fresh packings)\n\n";
  std::vector<std::pair<const char*, const char*>> tests{{"UCS", "ucs"},
                                                         {"Brazilian", "brazilian"}};
  if (g.triaxial.active()) tests.push_back({"triaxial", "triaxial"});
  int missing = 0;
  for (auto seed : opt.verify_seeds) {
    const std::string base = opt.output_dir + "/seed" + std::to_string(seed);
    md << "Seed " << seed << ":";
    for (const auto& [title, name] : tests)
      md << curve_link(title, base + "_" + name + "_curve.png", report_path, &missing);
    md << "\n\n";
  }
  if (missing > 0)
    md << line(
        "%d curves are missing: those tests were read back from the journal "
        "(PARAMS.yaml.journal), which keeps their results but not their curves, and no earlier "
        "run left them in %s. `rockdem verify PARAMS.yaml -o REPORT.yaml` reruns the tests and "
        "draws their curves in REPORT_runs/.\n\n",
        missing, opt.output_dir.c_str());
  io::write_file_atomically(report_path, md.str());
}

}  // namespace rockdem::calibrate
