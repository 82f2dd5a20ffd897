#include "calibrate/params_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <utility>

#include "calibrate/lab_report.hpp"
#include "io/atomic_file.hpp"
#include "io/timestamp.hpp"
#include "rockdem_commit.hpp"  // generated at build time

namespace rockdem::calibrate {
namespace {

std::string with_unit(double value, const char* unit) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g %s", value, unit);
  return buffer;
}

void emit_statistic(YAML::Emitter& y, const char* key, const Statistic& s, double scale,
                    const char* unit) {
  y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  if (scale == 1.0) {
    y << YAML::Key << "mean" << YAML::Value << s.mean << YAML::Key << "std" << YAML::Value << s.std;
  } else {
    y << YAML::Key << "mean" << YAML::Value << with_unit(s.mean / scale, unit) << YAML::Key << "std"
      << YAML::Value << with_unit(s.std / scale, unit);
  }
  y << YAML::Key << "n" << YAML::Value << s.n;
  y << YAML::Key << "values" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : s.values) y << v / scale;
  y << YAML::EndSeq << YAML::EndMap;
}

void emit_seeds(YAML::Emitter& y, const char* key, const std::vector<std::uint64_t>& seeds) {
  y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (auto s : seeds) y << s;
  y << YAML::EndSeq;
}

void emit_achieved(YAML::Emitter& y, const char* key, const Achieved& a) {
  y << YAML::Key << key << YAML::Value << YAML::BeginMap;
  emit_statistic(y, "E", a.E, 1e6, "MPa");
  emit_statistic(y, "nu", a.nu, 1.0, "");
  emit_statistic(y, "sigma_c", a.sigma_c, 1e6, "MPa");
  emit_statistic(y, "sigma_t", a.sigma_t, 1e6, "MPa");
  if (a.sigma_1.n > 0) emit_statistic(y, "sigma_1", a.sigma_1, 1e6, "MPa");
  if (!a.elastic.seeds.empty()) {
    y << YAML::Key << "elastic_packings" << YAML::Value << YAML::Flow << YAML::BeginMap;
    emit_seeds(y, "seeds", a.elastic.seeds);
    y << YAML::Key << "E_factor" << YAML::Value << a.elastic.modulus_factor << YAML::Key
      << "nu_offset" << YAML::Value << a.elastic.poisson_offset;
    y << YAML::Key << "full_E" << YAML::Value << YAML::BeginSeq;
    for (double v : a.elastic.full_E) y << v / 1e6;
    y << YAML::EndSeq << YAML::Key << "full_nu" << YAML::Value << a.elastic.full_nu << YAML::EndMap
      << YAML::Comment(
             "E and nu above: elastic-only tests on these packings, carried from the full "
             "tests on the first ones (full_E in MPa, full_nu; x E_factor, + nu_offset; "
             "docs/calibration.md, \"Elastic packings\")");
  }
  y << YAML::EndMap;
}

void emit_target(YAML::Emitter& y, const CalibrationTarget& g) {
  y << YAML::Key << "target" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "E"
    << YAML::Value << with_unit(g.E / 1e6, "MPa") << YAML::Key << "nu" << YAML::Value << g.nu
    << YAML::Key << "sigma_c" << YAML::Value << with_unit(g.sigma_c / 1e6, "MPa") << YAML::Key
    << "sigma_t" << YAML::Value << with_unit(g.sigma_t / 1e6, "MPa") << YAML::EndMap;
  y << YAML::Key << "tolerance" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "E"
    << YAML::Value << g.tolerance.E << YAML::Key << "nu" << YAML::Value << g.tolerance.nu
    << YAML::Key << "sigma_c" << YAML::Value << g.tolerance.sigma_c << YAML::Key << "sigma_t"
    << YAML::Value << g.tolerance.sigma_t;
  if (g.triaxial.active()) y << YAML::Key << "sigma_1" << YAML::Value << g.tolerance.sigma_1;
  y << YAML::EndMap << YAML::Comment("relative, nu absolute");
  if (!g.triaxial.active()) return;
  y << YAML::Key << "triaxial" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "sigma_3" << YAML::Value << with_unit(g.triaxial.sigma_3 / 1e6, "MPa") << YAML::Key
    << "sigma_1" << YAML::Value << with_unit(g.triaxial.sigma_1 / 1e6, "MPa");
  if (g.triaxial.hoek_brown_m > 0.0)
    y << YAML::Key << "hoek_brown_m" << YAML::Value << g.triaxial.hoek_brown_m;
  y << YAML::EndMap << YAML::Comment("target: peak axial stress at the confining stress");
}

// sigma_1 of a report or PARAMS.yaml: against the triaxial target, if any.
void emit_errors(YAML::Emitter& y, const CalibrationTarget& g, const Achieved& a) {
  y << YAML::Key << "errors" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "E"
    << YAML::Value << a.E.mean / g.E - 1.0 << YAML::Key << "nu" << YAML::Value << a.nu.mean - g.nu
    << YAML::Key << "sigma_c" << YAML::Value << a.sigma_c.mean / g.sigma_c - 1.0 << YAML::Key
    << "sigma_t" << YAML::Value << a.sigma_t.mean / g.sigma_t - 1.0;
  if (g.triaxial.active())
    y << YAML::Key << "sigma_1" << YAML::Value << a.sigma_1.mean / g.triaxial.sigma_1 - 1.0;
  y << YAML::EndMap;
}

// Per property: the verified error in standard errors of the fitting and verification draws.
void emit_noise(YAML::Emitter& y, const CalibrationTarget& g, const AchievedNoise& n) {
  if (!n.E.estimated) return;
  y << YAML::Key << "noise" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, symbol, c, tolerance, relative] : noise_rows(g, n))
    y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "scatter"
      << YAML::Value << c->scatter << YAML::Key << "std_error" << YAML::Value << c->std_error
      << YAML::Key << "z" << YAML::Value << c->z() << YAML::Key << "packings_needed" << YAML::Value
      << c->packings_needed << YAML::EndMap;
  y << YAML::EndMap
    << YAML::Comment(
           "scatter per packing and the error's standard error, relative (nu absolute); z = "
           "error/std_error; packings_needed: fitting and verification packings each for two "
           "standard errors within the tolerance (docs/calibration.md, \"Verification noise\")");
}

// Only where the rerun shares packings with the file's verification.
void emit_change(YAML::Emitter& y, const AchievedChange& c) {
  if (c.E.pairs == 0 && c.sigma_c.pairs == 0) return;
  y << YAML::Key << "change_against_file" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "pairs" << YAML::Value << c.sigma_c.pairs
    << YAML::Comment("packings rerun that the file verified; changes paired packing by packing");
  if (c.E.pairs != c.sigma_c.pairs)
    y << YAML::Key << "elastic_pairs" << YAML::Value << c.E.pairs
      << YAML::Comment("of E and nu, over the elastic packings both measured");
  for (const auto& [key, d] :
       {std::pair{"E", &c.E}, std::pair{"nu", &c.nu}, std::pair{"sigma_c", &c.sigma_c},
        std::pair{"sigma_t", &c.sigma_t}, std::pair{"sigma_1", &c.sigma_1}}) {
    if (d->pairs == 0) continue;  // σ1 where either side ran no triaxial prisms
    y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "mean"
      << YAML::Value << d->mean << YAML::Key << "std_error" << YAML::Value << d->std_error
      << YAML::EndMap;
  }
  y << YAML::EndMap << YAML::Comment("relative, nu absolute; std_error 0 with one pair");
}

}  // namespace

void write_params(const std::string& path, const CalibrationTarget& g, const CalibrationOptions& o,
                  const CalibrationOutcome& c, const ParamsProvenance& p) {
  const CalibrationSetup& s = o.setup;
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::Comment("rockdem calibrate: micro-parameters fitted to " + g.source);
  y << YAML::BeginMap;
  y << YAML::Key << "rock" << YAML::Value << g.rock;
  y << YAML::Key << "status" << YAML::Value << status_name(c.status);
  y << YAML::Key << "material" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "k_n" << YAML::Value << with_unit(c.micro.k_n, "N/m");
  y << YAML::Key << "k_T" << YAML::Value << with_unit(c.micro.k_T, "N/m");
  y << YAML::Key << "R_n" << YAML::Value << with_unit(c.micro.R_n, "N");
  y << YAML::Key << "R_T" << YAML::Value << with_unit(c.micro.R_T, "N");
  y << YAML::Key << "friction" << YAML::Value << c.micro.friction;
  if (s.rolling_friction > 0.0)
    y << YAML::Key << "rolling_friction" << YAML::Value << s.rolling_friction;
  y << YAML::Key << "density" << YAML::Value << with_unit(s.density, "kg/m^3");
  y << YAML::EndMap << YAML::Comment("usable as the material: of a ucs, brazilian or cut config");
  y << YAML::Key << "specimen" << YAML::Value << YAML::BeginMap;
  // Exact to the last bit (metres, 17 digits): packings are chaotic in their inputs, and
  // `rockdem verify` must rebuild the very same ones.
  y << YAML::Key << "radius" << YAML::Value << with_unit(s.radius, "m");
  y << YAML::Key << "radius_ratio" << YAML::Value << s.radius_ratio;
  y << YAML::Key << "resolution" << YAML::Value << s.resolution
    << YAML::Comment("particles across the specimen diameter, D/(2r)");
  y << YAML::Key << "bond_gap" << YAML::Value << s.bond_gap;
  if (s.slit_fraction > 0.0)
    y << YAML::Key << "slit_fraction" << YAML::Value << s.slit_fraction
      << YAML::Comment("bonded pairs installed as slit interfaces");
  if (s.discs_per_packing > 1)
    y << YAML::Key << "discs_per_packing" << YAML::Value << s.discs_per_packing
      << YAML::Comment("Brazilian discs per packing seed; sigma_t is their mean");
  if (s.elastic_packings > 0)
    y << YAML::Key << "elastic_packings" << YAML::Value << s.elastic_packings
      << YAML::Comment("packings a side that E and nu are measured on");
  y << YAML::Key << "ucs" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "shape"
    << YAML::Value << "cylinder" << YAML::Key << "diameter" << YAML::Value
    << with_unit(s.diameter() * 1e3, "mm") << YAML::Key << "height" << YAML::Value
    << with_unit(s.ucs_height() * 1e3, "mm") << YAML::EndMap;
  y << YAML::Key << "brazilian" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "shape" << YAML::Value << "disc" << YAML::Key << "diameter" << YAML::Value
    << with_unit(s.diameter() * 1e3, "mm") << YAML::Key << "height" << YAML::Value
    << with_unit(s.disc_thickness() * 1e3, "mm") << YAML::EndMap;
  if (s.confining_stress > 0.0)
    y << YAML::Key << "triaxial" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "shape" << YAML::Value << "prism" << YAML::Key << "width" << YAML::Value
      << with_unit(s.diameter() * 1e3, "mm") << YAML::Key << "height" << YAML::Value
      << with_unit(s.ucs_height() * 1e3, "mm") << YAML::Key << "stop_fraction" << YAML::Value
      << s.triaxial_stop_fraction << YAML::EndMap;
  y << YAML::EndMap;
  y << YAML::Key << "damping" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "local"
    << YAML::Value << s.local_damping << YAML::Key << "viscous" << YAML::Value << 0.0
    << YAML::EndMap;
  y << YAML::Key << "loading" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "dimensionless_rate" << YAML::Value << s.dimensionless_rate
    << YAML::Comment("strain rate x H x sqrt(density r / k_n) x k_n r / R_n");
  y << YAML::Key << "ucs_strain_rate" << YAML::Value
    << with_unit(s.strain_rate(c.micro.k_n, c.micro.R_n, s.ucs_height()), "1/s");
  y << YAML::Key << "brazilian_strain_rate" << YAML::Value
    << with_unit(s.strain_rate(c.micro.k_n, c.micro.R_n, s.diameter()), "1/s");
  y << YAML::Key << "approach_factor" << YAML::Value << s.approach_factor;
  y << YAML::Key << "control" << YAML::Value << loading_control_name(s.control)
    << YAML::Comment("when the platen speed is set: docs/laboratory.md, \"Loading control\"");
  y << YAML::Key << "elastic_rate" << YAML::Value << s.elastic_rate
    << YAML::Comment("dimensionless rate of the elastic-only probes");
  if (c.elastic_packing_strain > 0.0)
    y << YAML::Key << "elastic_packing_strain" << YAML::Value << c.elastic_packing_strain
      << YAML::Comment("platen strain of the elastic packings' tests, 0.4 x the fit's sigma_c/E");
  y << YAML::EndMap;
  y << YAML::Key << "time_step" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "safety" << YAML::Value << s.time_step_safety;
  if (s.time_step_estimate != kernel::TimeStepEstimate::kElement)
    y << YAML::Key << "estimate" << YAML::Value
      << kernel::time_step_estimate_name(s.time_step_estimate);
  y << YAML::EndMap;
  y << YAML::Key << "dimensionless" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "k_T/k_n" << YAML::Value << c.point.stiffness_ratio;
  y << YAML::Key << "R_T/R_n" << YAML::Value << c.point.strength_ratio;
  y << YAML::Key << "R_n/(k_n r)" << YAML::Value << c.stretch
    << YAML::Comment("breaking stretch of the result");
  y << YAML::Key << "E r/k_n" << YAML::Value << c.fit_response.modulus;
  y << YAML::Key << "sigma_c r^2/R_n" << YAML::Value << c.fit_response.compressive;
  y << YAML::Key << "sigma_t r^2/R_n" << YAML::Value << c.fit_response.tensile;
  y << YAML::EndMap << YAML::Comment("means over the fitting packings");
  emit_target(y, g);
  if (g.strength_ratio > 0.0)
    y << YAML::Key << "strength_ratio_fixed" << YAML::Value << g.strength_ratio
      << YAML::Comment("R_T/R_n held by the target file, not searched");
  emit_achieved(y, "achieved", c.verified);
  emit_errors(y, g, c.verified);
  y << YAML::Comment("verified means against targets; relative, nu absolute");
  emit_noise(y, g, achieved_noise(g, c.fitted, c.verified));
  y << YAML::Key << "fitting" << YAML::Value << YAML::BeginMap;
  emit_seeds(y, "seeds", o.fit_seeds);
  if (o.screening_packings > 0 && o.screening_packings < static_cast<int>(o.fit_seeds.size()))
    y << YAML::Key << "screening_packings" << YAML::Value << o.screening_packings
      << YAML::Comment("the first of the seeds; elastic search and first strength probes");
  emit_achieved(y, "achieved", c.fitted);
  y << YAML::EndMap;
  y << YAML::Key << "verification" << YAML::Value << YAML::BeginMap;
  emit_seeds(y, "seeds", o.verify_seeds);
  y << YAML::EndMap;
  if (c.status == CalibrationStatus::kUnreachable) {
    y << YAML::Key << "unreachable" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "unmet" << YAML::Value << c.unmet;
    y << YAML::Key << "closest_point" << YAML::Value
      << "the material above: the weighted least-squares compromise";
    y << YAML::Key << "model_option" << YAML::Value << c.suggestion;
    if (!c.undetermined.empty()) {
      y << YAML::Key << "strength_ratio_family" << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::Key << "from" << YAML::Value << c.strength_ratio_family_min << YAML::Key << "to"
        << YAML::Value << c.strength_ratio_family_max << YAML::EndMap
        << YAML::Comment("R_T/R_n [-] at which the strengths stay within a tolerance");
      y << YAML::Key << "undetermined" << YAML::Value << c.undetermined;
    }
    y << YAML::EndMap;
  }
  y << YAML::Key << "cost" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "elastic_probes" << YAML::Value << c.elastic_runs
    << YAML::Comment("small-strain UCS, unbreakable bonds");
  y << YAML::Key << "strength_probes" << YAML::Value << c.strength_runs
    << YAML::Comment("UCS + Brazilian to just past the peak");
  y << YAML::Key << "verification_runs" << YAML::Value << c.verify_runs
    << YAML::Comment("full UCS + Brazilian");
  y << YAML::Key << "full_runs" << YAML::Value << c.strength_runs + c.verify_runs;
  y << YAML::Key << "laboratory_tests" << YAML::Value << c.laboratory_tests
    << YAML::Comment("UCS and Brazilian tests used, journaled ones included");
  y << YAML::Key << "simulated_now" << YAML::Value << c.simulated_tests
    << YAML::Comment("of those, simulated by this invocation");
  y << YAML::Key << "read_from_journal" << YAML::Value << c.journaled;
  y << YAML::Key << "dem_seconds" << YAML::Value << c.dem_seconds
    << YAML::Comment(
           "DEM wall time of all those tests, summed; a test run alone uses every thread");
  y << YAML::Key << "wall_seconds" << YAML::Value << p.wall_seconds
    << YAML::Comment("this invocation");
  y << YAML::Key << "threads" << YAML::Value << p.threads;
  y << YAML::EndMap;
  y << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "rockdem" << YAML::Value << ROCKDEM_VERSION;
  y << YAML::Key << "commit" << YAML::Value << ROCKDEM_COMMIT;
  y << YAML::Key << "date" << YAML::Value << io::utc_timestamp();
  y << YAML::Key << "target_file" << YAML::Value << p.target_file;
  y << YAML::Key << "command" << YAML::Value << p.command;
  emit_input_hashes(y, p.command, {p.target_file});
  y << YAML::EndMap;
  y << YAML::EndMap;
  io::write_file_atomically(path, std::string(y.c_str()) + "\n");
}

namespace {

// The triaxial target and the verification's confined prism, as write_params wrote them.
void read_triaxial(const io::ConfigNode& root, ParamsFile& f) {
  using io::Range;
  namespace dim = io::dim;
  if (!root.has("triaxial")) return;
  const io::ConfigNode t = root.section("triaxial");
  t.allow_keys({"sigma_3", "sigma_1", "hoek_brown_m"});
  TriaxialTarget& g = f.target.triaxial;
  g.sigma_3 = t.quantity("sigma_3", dim::kPressure, Range::positive());
  g.sigma_1 = t.quantity("sigma_1", dim::kPressure, Range::positive());
  // write_params leaves m out for a {sigma_3, sigma_1} target; 0 is "none", not a value to check.
  if (t.has("hoek_brown_m")) g.hoek_brown_m = t.number("hoek_brown_m", Range::positive());
  f.setup.confining_stress = g.sigma_3;
  const io::ConfigNode prism = root.section("specimen").section("triaxial");
  prism.allow_keys({"shape", "width", "height", "stop_fraction"});
  f.setup.triaxial_stop_fraction =
      prism.number("stop_fraction", Range::open(0.0, 1.0), f.setup.triaxial_stop_fraction);
}

// `achieved.*.values`, one per verification packing; the moduli and strengths are in MPa, the
// unit params_file writes their means in. A file whose verification ran nothing (empty lists)
// stores no values.
void read_verified(const io::ConfigNode& root, ParamsFile& f) {
  if (!root.has("achieved")) return;
  const io::ConfigNode a = root.section("achieved");
  a.allow_keys({"E", "nu", "sigma_c", "sigma_t", "sigma_1", "elastic_packings"});
  Achieved v;
  if (a.has("elastic_packings")) {
    const io::ConfigNode e = a.section("elastic_packings");
    e.allow_keys({"seeds", "E_factor", "nu_offset", "full_E", "full_nu"});
    for (long s : e.integer_list("seeds", 0, kMaxPackingSeed, {}))
      v.elastic.seeds.push_back(static_cast<std::uint64_t>(s));
    if (v.elastic.seeds.size() < f.verify_seeds.size() ||
        !std::equal(f.verify_seeds.begin(), f.verify_seeds.end(), v.elastic.seeds.begin()))
      e.fail("seeds", "must begin with verification.seeds");
    v.elastic.modulus_factor = e.number("E_factor", io::Range::positive(), 1.0);
    v.elastic.poisson_offset = e.number("nu_offset", io::Range::closed(-1.0, 1.0), 0.0);
    v.elastic.full_E = e.number_list("full_E", io::Range::positive());
    for (double& x : v.elastic.full_E) x *= 1e6;
    v.elastic.full_nu = e.number_list("full_nu", io::Range::closed(-1.0, 1.0));
    for (const auto* list : {&v.elastic.full_E, &v.elastic.full_nu})
      if (!list->empty() && list->size() != f.verify_seeds.size())
        e.fail(list == &v.elastic.full_E ? "full_E" : "full_nu",
               "has " + std::to_string(list->size()) + " entries, but verification.seeds " +
                   std::to_string(f.verify_seeds.size()));
  }
  const auto values = [&](const char* key, io::Range range, double scale, bool carried) {
    const io::ConfigNode s = a.section(key);
    s.allow_keys({"mean", "std", "n", "values"});
    std::vector<double> list = s.number_list("values", range);
    const auto& seeds = carried ? v.elastic.seeds : f.verify_seeds;
    if (!list.empty() && list.size() != seeds.size())
      s.fail("values", "has " + std::to_string(list.size()) + " entries, but " +
                           (carried ? "achieved.elastic_packings.seeds " : "verification.seeds ") +
                           std::to_string(seeds.size()));
    for (double& x : list) x *= scale;
    return statistic_of(list);
  };
  const bool elastic = !v.elastic.seeds.empty();
  v.E = values("E", io::Range::positive(), 1e6, elastic);
  v.nu = values("nu", io::Range::closed(-1.0, 1.0), 1.0, elastic);
  v.sigma_c = values("sigma_c", io::Range::positive(), 1e6, false);
  v.sigma_t = values("sigma_t", io::Range::positive(), 1e6, false);
  if (a.has("sigma_1")) v.sigma_1 = values("sigma_1", io::Range::positive(), 1e6, false);
  if (v.E.n > 0 && v.nu.n > 0 && v.sigma_c.n > 0 && v.sigma_t.n > 0) f.verified = v;
}

}  // namespace

ParamsFile read_params(const io::ConfigNode& root) {
  using io::Range;
  namespace dim = io::dim;
  ParamsFile f;
  root.allow_keys({"rock",        "status",   "material",   "specimen",
                   "damping",     "loading",  "time_step",  "dimensionless",
                   "target",      "triaxial", "tolerance",  "achieved",
                   "errors",      "noise",    "fitting",    "verification",
                   "unreachable", "cost",     "provenance", "strength_ratio_fixed"});
  f.rock = root.text("rock", {}, "rock");
  f.status = root.text("status", {"calibrated", "unreachable", "unverified"});
  const io::ConfigNode m = root.section("material");
  if (!root.has("material")) root.fail("material", "is missing");
  // A calibration fits only these: a file carrying other material options was not made by it.
  m.allow_keys({"k_n", "k_T", "R_n", "R_T", "friction", "rolling_friction", "density"});
  f.micro.k_n = m.quantity("k_n", dim::kStiffness, Range::positive());
  f.micro.k_T = m.quantity("k_T", dim::kStiffness, Range::positive());
  f.micro.R_n = m.quantity("R_n", dim::kForce, Range::positive());
  f.micro.R_T = m.quantity("R_T", dim::kForce, Range::positive());
  f.micro.friction = m.number("friction", Range::closed(0.0, 10.0));
  CalibrationSetup& s = f.setup;
  s.density = m.quantity("density", dim::kDensity, Range::positive());
  if (!root.has("specimen")) root.fail("specimen", "is missing");
  const io::ConfigNode sp = root.section("specimen");
  sp.allow_keys({"radius", "radius_ratio", "resolution", "bond_gap", "slit_fraction",
                 "discs_per_packing", "elastic_packings", "ucs", "brazilian", "triaxial"});
  s.radius = sp.quantity("radius", dim::kLength, Range::positive());
  s.radius_ratio = sp.number("radius_ratio", Range::closed(1.0, 10.0));
  s.resolution = sp.number("resolution", Range::closed(8.0, 200.0));
  s.bond_gap = sp.number("bond_gap", Range::closed(0.0, 1.0));
  s.slit_fraction = sp.number("slit_fraction", slit_fraction_range(), 0.0);
  s.discs_per_packing = static_cast<int>(sp.integer("discs_per_packing", 1, 64, 1));
  s.elastic_packings = static_cast<int>(sp.integer("elastic_packings", 0, kMaxElasticPackings, 0));
  s.rolling_friction = m.number("rolling_friction", Range::closed(0.0, 10.0), 0.0);
  s.local_damping = root.section("damping").number("local", Range{0.0, 1.0, false, true}, 0.7);
  root.section("damping").allow_keys({"local", "viscous"});
  root.section("time_step").allow_keys({"safety", "estimate"});
  const io::ConfigNode l = root.section("loading");
  l.allow_keys({"dimensionless_rate", "ucs_strain_rate", "brazilian_strain_rate", "approach_factor",
                "control", "elastic_rate", "elastic_packing_strain"});
  s.dimensionless_rate =
      l.number("dimensionless_rate", Range::open(0.0, 1.0), s.dimensionless_rate);
  s.approach_factor = l.number("approach_factor", Range::closed(1.0, 100.0), s.approach_factor);
  s.control = read_loading_control(l, LoadingControl::kOutputSamples);
  s.elastic_rate = l.number("elastic_rate", Range::open(0.0, 1.0), s.elastic_rate);
  // Absent before stop 45: those files' elastic packings ran at the search's strain.
  if (l.has("elastic_packing_strain"))
    s.elastic_packing_strain = l.number("elastic_packing_strain", Range::open(0.0, 0.5));
  s.time_step_safety =
      root.section("time_step").number("safety", Range{0.0, 2.0, true, false}, 0.9);
  // Absent before stop 47: those files were made with the element bound.
  s.time_step_estimate =
      read_time_step_estimate(root.section("time_step"), kernel::TimeStepEstimate::kElement);
  if (!root.has("target")) root.fail("target", "is missing");
  const io::ConfigNode t = root.section("target");
  t.allow_keys({"E", "nu", "sigma_c", "sigma_t"});
  f.target.rock = f.rock;
  f.target.source = root.file();
  f.target.E = t.quantity("E", dim::kPressure, Range::positive());
  f.target.nu = t.number("nu", Range::open(0.0, 0.5));
  f.target.sigma_c = t.quantity("sigma_c", dim::kPressure, Range::positive());
  f.target.sigma_t = t.quantity("sigma_t", dim::kPressure, Range::positive());
  f.target.density = s.density;
  f.target.friction = f.micro.friction;
  f.target.bond_gap = s.bond_gap;
  f.target.slit_fraction = s.slit_fraction;
  f.target.rolling_friction = s.rolling_friction;
  f.target.discs_per_packing = s.discs_per_packing;
  const io::ConfigNode tol = root.section("tolerance");
  tol.allow_keys({"E", "nu", "sigma_c", "sigma_t", "sigma_1"});
  f.target.tolerance.E = tol.number("E", Range::open(0.0, 1.0), 0.02);
  f.target.tolerance.nu = tol.number("nu", Range::open(0.0, 0.5), 0.01);
  f.target.tolerance.sigma_c = tol.number("sigma_c", Range::open(0.0, 1.0), 0.03);
  f.target.tolerance.sigma_t = tol.number("sigma_t", Range::open(0.0, 1.0), 0.03);
  f.target.tolerance.sigma_1 = tol.number("sigma_1", Range::open(0.0, 1.0), 0.05);
  // A target that fixed R_T/R_n: write_params records it, and a rerun keeps to the same file.
  if (root.has("strength_ratio_fixed"))
    f.target.strength_ratio = root.number("strength_ratio_fixed", Range::closed(1.0, 8.0));
  read_triaxial(root, f);
  for (long v : root.section("fitting").integer_list("seeds", 0, kMaxPackingSeed, {1, 2, 3}))
    f.fit_seeds.push_back(static_cast<std::uint64_t>(v));
  for (long v :
       root.section("verification").integer_list("seeds", 0, kMaxPackingSeed, {1001, 1002, 1003}))
    f.verify_seeds.push_back(static_cast<std::uint64_t>(v));
  for (const auto& [section, seeds] :
       {std::pair{"fitting", &f.fit_seeds}, std::pair{"verification", &f.verify_seeds}})
    if (const std::string bad = disc_packing_out_of_range(*seeds, s.discs_per_packing);
        !bad.empty())
      root.section(section).fail("seeds", bad);
  read_verified(root, f);
  const io::ConfigNode fit = root.section("fitting").section("achieved");
  if (fit.has("elastic_packings"))
    for (long v : fit.section("elastic_packings").integer_list("seeds", 0, kMaxPackingSeed, {}))
      f.fit_elastic_seeds.push_back(static_cast<std::uint64_t>(v));
  return f;
}

std::string verify_report_yaml(const ParamsFile& p, const Achieved& a,
                               const std::vector<std::uint64_t>& seeds, bool within,
                               double dimensionless_rate, const AchievedChange& change,
                               const AchievedNoise& noise) {
  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::BeginMap;
  y << YAML::Key << "rock" << YAML::Value << p.rock;
  y << YAML::Key << "params" << YAML::Value << p.target.source;
  y << YAML::Key << "within_tolerance" << YAML::Value << within;
  emit_seeds(y, "seeds", seeds);
  y << YAML::Key << "loading" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "dimensionless_rate" << YAML::Value << dimensionless_rate << YAML::Key << "file_rate"
    << YAML::Value << p.setup.dimensionless_rate << YAML::EndMap
    << YAML::Comment("the strength tests' rate here and in the file");
  emit_achieved(y, "achieved", a);
  emit_change(y, change);
  emit_target(y, p.target);
  emit_errors(y, p.target, a);
  emit_noise(y, p.target, noise);
  y << YAML::Key << "provenance" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "rockdem" << YAML::Value << ROCKDEM_VERSION << YAML::Key << "commit" << YAML::Value
    << ROCKDEM_COMMIT << YAML::Key << "date" << YAML::Value << io::utc_timestamp() << YAML::EndMap;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace rockdem::calibrate
