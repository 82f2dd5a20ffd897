#include "calibrate/calibration.hpp"

#include <ceres/ceres.h>
#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "calibrate/balanced_runs.hpp"
#include "calibrate/elastic_packings.hpp"
#include "calibrate/hoek_brown.hpp"
#include "calibrate/probe.hpp"

namespace rockdem::calibrate {
namespace {

// A standard laboratory specimen diameter when only the resolution is given [m].
constexpr double kDefaultDiameter = 0.05;
constexpr double kDefaultResolution = 14.0;

double square(double x) { return x * x; }

std::string format(const char* fmt, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

// The surrogate: fitted curves plus the correction of the elastic curves to full tests.
struct Surrogate {
  const CalibrationOutcome* o;
  double nu(double s) const { return o->poisson(s) + o->poisson_offset; }
  double modulus(double s) const { return o->modulus(s) * o->modulus_factor; }
  double z(double stretch) const { return std::log(stretch / o->stretch_reference); }
  double compressive(double q, double stretch) const { return o->compressive(q, z(stretch)); }
  double tensile(double q, double stretch) const { return o->tensile(q, z(stretch)); }
};

// R_n / r^2 that best fits both strengths for dimensionless strengths c, t (weighted least
// squares of the relative errors, in closed form).
double strength_scale(double c, double t, const CalibrationTarget& g) {
  const double u = c / g.sigma_c, v = t / g.sigma_t;
  const double wc = 1.0 / square(g.tolerance.sigma_c), wt = 1.0 / square(g.tolerance.sigma_t);
  return (u * wc + v * wt) / (u * u * wc + v * v * wt);
}

// Residuals in units of the tolerance, for dimensionless responses at some (s, q) and the
// scales k_n [N/m] and rho = R_n / r^2 [Pa].
struct Residuals {
  double E = 0, nu = 0, sigma_c = 0, sigma_t = 0;
  double norm2() const { return E * E + nu * nu + sigma_c * sigma_c + sigma_t * sigma_t; }
  bool within(double fraction) const {
    return std::max({std::abs(E), std::abs(nu), std::abs(sigma_c), std::abs(sigma_t)}) <= fraction;
  }
};

Residuals residuals(const DimensionlessMacro& d, double k_n, double rho, double r,
                    const CalibrationTarget& g, bool with_strength) {
  Residuals res;
  res.E = (d.modulus * k_n / r / g.E - 1.0) / g.tolerance.E;
  res.nu = (d.poisson - g.nu) / g.tolerance.nu;
  if (with_strength) {
    res.sigma_c = (d.compressive * rho / g.sigma_c - 1.0) / g.tolerance.sigma_c;
    res.sigma_t = (d.tensile * rho / g.sigma_t - 1.0) / g.tolerance.sigma_t;
  }
  return res;
}

// The strengths depend on the breaking stretch beta = R_n/(k_n r) = rho E* / E, which depends
// on the strengths: a fixed point, contracting since |d ln sigma / d ln beta| < 1.
// `strengths_at(beta, d)` fills d's strengths; d->modulus must be set. Returns rho = R_n / r^2.
template <class StrengthsAt>
double settle_stretch(const CalibrationTarget& g, double start, DimensionlessMacro* d,
                      StrengthsAt strengths_at) {
  double stretch = start, rho = 0.0;
  for (int k = 0; k < 40; ++k) {
    strengths_at(stretch, d);
    rho = strength_scale(d->compressive, d->tensile, g);
    const double next = rho * d->modulus / g.E;
    if (std::abs(next / stretch - 1.0) < 1e-12) break;
    stretch = next;
  }
  return rho;
}

// The surrogate's strengths at q, at the stretch they imply.
double surrogate_strengths(const Surrogate& model, const CalibrationTarget& g, double q,
                           DimensionlessMacro* d) {
  return settle_stretch(g, model.o->stretch_reference, d,
                        [&](double stretch, DimensionlessMacro* out) {
                          out->compressive = model.compressive(q, stretch);
                          out->tensile = model.tensile(q, stretch);
                        });
}

// The reduced objective on the surrogate: k_n and R_n eliminated in closed form.
struct ReducedProblem {
  Surrogate model;
  const CalibrationTarget* target;
  bool with_strength;
  bool search_q;  // false: q held at fixed_log_q (elastic phase, or fixed by the target)
  double fixed_log_q;
  double operator()(const double* x) const {
    const double s = std::exp(x[0]);
    const double q = std::exp(search_q ? x[1] : fixed_log_q);
    DimensionlessMacro d{model.modulus(s), model.nu(s), 0, 0};
    double rho = 1.0;
    if (with_strength) rho = surrogate_strengths(model, *target, q, &d);
    const double r = 1.0;  // k_n in units of E r: the E residual is zero by construction
    return residuals(d, target->E * r / d.modulus, rho, r, *target, with_strength).norm2();
  }
};

double nlopt_objective(unsigned n, const double* x, double*, void* data) {
  (void)n;
  return (*static_cast<const ReducedProblem*>(data))(x);
}

// Bounded derivative-free search: DIRECT-L over the whole box, then BOBYQA from its best.
std::vector<double> search(const ReducedProblem& problem, const std::vector<double>& lower,
                           const std::vector<double>& upper, double* best_value) {
  const unsigned n = static_cast<unsigned>(lower.size());
  std::vector<double> x(n);
  for (unsigned i = 0; i < n; ++i) x[i] = 0.5 * (lower[i] + upper[i]);
  for (nlopt_algorithm algorithm : {NLOPT_GN_DIRECT_L, NLOPT_LN_BOBYQA}) {
    nlopt_opt opt = nlopt_create(algorithm, n);
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_min_objective(opt, nlopt_objective, const_cast<ReducedProblem*>(&problem));
    nlopt_set_maxeval(opt, algorithm == NLOPT_GN_DIRECT_L ? 600 : 300);
    nlopt_set_xtol_rel(opt, 1e-6);
    double value = 0.0;
    nlopt_optimize(opt, x.data(), &value);  // a failure code leaves the best point found
    *best_value = value;
    nlopt_destroy(opt);
  }
  return x;
}

// The joint weighted least-squares problem of all four residuals over (ln s, ln q, ln k_n,
// ln R_n/r^2), solved by Ceres from the search's point.
struct JointResidual {
  Surrogate model;
  const CalibrationTarget* target;
  double radius;
  bool operator()(const double* const* p, double* out) const {
    const double s = std::exp(p[0][0]), q = std::exp(p[0][1]);
    const double k_n = std::exp(p[0][2]), rho = std::exp(p[0][3]);
    const double stretch = rho * radius / k_n;
    const DimensionlessMacro d{model.modulus(s), model.nu(s), model.compressive(q, stretch),
                               model.tensile(q, stretch)};
    const Residuals r = residuals(d, k_n, rho, radius, *target, true);
    out[0] = r.E;
    out[1] = r.nu;
    out[2] = r.sigma_c;
    out[3] = r.sigma_t;
    return true;
  }
};

struct Proposal {
  DimensionlessMicro point;
  double k_n = 0, rho = 0;
  double predicted = 0;  ///< predicted sum of squared residuals (units of tolerance)
};

Proposal propose(const CalibrationOutcome& o, const CalibrationTarget& g,
                 const CalibrationOptions& opt, bool with_strength) {
  const Surrogate model{&o};
  const bool search_q = with_strength && opt.strength_ratio_min < opt.strength_ratio_max;
  const double fixed_log_q =
      std::log(with_strength ? opt.strength_ratio_min : o.point.strength_ratio);
  const ReducedProblem reduced{model, &g, with_strength, search_q, fixed_log_q};
  std::vector<double> lower{std::log(opt.stiffness_ratio_min)};
  std::vector<double> upper{std::log(opt.stiffness_ratio_max)};
  if (search_q) {
    lower.push_back(std::log(opt.strength_ratio_min));
    upper.push_back(std::log(opt.strength_ratio_max));
  }
  Proposal p;
  const std::vector<double> x = search(reduced, lower, upper, &p.predicted);
  const double log_q = search_q ? x[1] : fixed_log_q;
  p.point = {std::exp(x[0]), std::exp(log_q), g.friction};
  const double r = opt.setup.radius;
  p.k_n = g.E * r / model.modulus(p.point.stiffness_ratio);
  if (!with_strength) return p;  // first_guess() sets R_n of elastic probes
  DimensionlessMacro d{model.modulus(p.point.stiffness_ratio), 0, 0, 0};
  p.rho = surrogate_strengths(model, g, p.point.strength_ratio, &d);
  std::vector<double> params{x[0], log_q, std::log(p.k_n), std::log(p.rho)};
  ceres::Problem problem;
  auto* cost = new ceres::DynamicNumericDiffCostFunction<JointResidual, ceres::CENTRAL>(
      new JointResidual{model, &g, r});
  cost->AddParameterBlock(4);
  cost->SetNumResiduals(4);
  problem.AddResidualBlock(cost, nullptr, params.data());
  for (std::size_t i = 0; i < lower.size(); ++i) {
    problem.SetParameterLowerBound(params.data(), static_cast<int>(i), lower[i]);
    problem.SetParameterUpperBound(params.data(), static_cast<int>(i), upper[i]);
  }
  if (!search_q) problem.SetManifold(params.data(), new ceres::SubsetManifold(4, {1}));
  ceres::Solver::Options options;
  options.max_num_iterations = 100;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (summary.IsSolutionUsable() && 2.0 * summary.final_cost <= p.predicted) {
    p.point.stiffness_ratio = std::exp(params[0]);
    p.point.strength_ratio = std::exp(params[1]);
    p.k_n = std::exp(params[2]);
    p.rho = std::exp(params[3]);
    p.predicted = 2.0 * summary.final_cost;
  }
  return p;
}

// What the terminal says of a packing's discs that did not split from their centre.
std::string off_centre_note(int discs, int of) {
  if (discs == 0) return "";
  return format(discs < of ? "; %d of %d discs did not split from the centre (left out of sigma_t)"
                           : "; %d of %d discs did not split from the centre: sigma_t is not a "
                             "tensile strength",
                discs, of);
}

DimensionlessMacro mean_of(const std::vector<ProbeResult>& runs) {
  DimensionlessMacro m;
  for (const auto& r : runs) {
    m.modulus += r.response.modulus / runs.size();
    m.poisson += r.response.poisson / runs.size();
    m.compressive += r.response.compressive / runs.size();
    m.tensile += r.response.tensile / runs.size();
  }
  return m;
}

class Driver {
 public:
  Driver(const CalibrationTarget& g, const CalibrationOptions& opt, Journal& journal)
      : g_(g), opt_(opt), journal_(journal) {}

  CalibrationOutcome run();

 private:
  std::vector<ProbeResult> probe(const MicroParameters& m, ProbeKind kind, int round);
  // screen: on the screening packings only (CalibrationOptions::screening_packings).
  std::vector<std::vector<ProbeResult>> probe_all(const std::vector<MicroParameters>& points,
                                                  ProbeKind kind, int round, bool screen);
  void record_probe(const MicroParameters& m, ProbeKind kind, int round,
                    const std::vector<ProbeResult>& runs);
  void count_cost(const ProbeResult& r, ProbeKind kind);
  std::size_t screening_count() const {
    const auto all = opt_.fit_seeds.size(), n = static_cast<std::size_t>(opt_.screening_packings);
    return n > 0 && n < all ? n : all;
  }
  bool screening() const { return screening_count() < opt_.fit_seeds.size(); }
  DimensionlessMacro screening_correction() const;
  MicroParameters micro_at(const DimensionlessMicro& p, double k_n, double rho) const {
    const double r2 = opt_.setup.radius * opt_.setup.radius;
    return {k_n, p.stiffness_ratio * k_n, rho * r2, p.strength_ratio * rho * r2, p.friction};
  }
  // k_n from the target E on the (corrected) elastic curve, R_n at the reference stretch.
  MicroParameters first_guess(const DimensionlessMicro& p) const {
    const double k_n = g_.E * opt_.setup.radius / Surrogate{&o_}.modulus(p.stiffness_ratio);
    return micro_at(p, k_n, o_.stretch_reference * k_n / opt_.setup.radius);
  }
  void refit();
  void say(const std::string& line) const {
    if (opt_.progress) opt_.progress(line);
  }
  void elastic_phase();
  bool strength_phase();
  void describe_unreachable(const DimensionlessMacro& d, double k_n, double rho);
  void describe_strength_ratio_family();
  // Visits R_T/R_n over its search box on an even grid of ~1 % steps in log q, both ends included.
  template <class Visit>
  void for_each_strength_ratio(Visit visit) const {
    const double lq_min = std::log(opt_.strength_ratio_min),
                 lq_max = std::log(opt_.strength_ratio_max);
    const int steps = std::max(1, static_cast<int>(std::ceil((lq_max - lq_min) / 0.01)));
    for (int k = 0; k <= steps; ++k) visit(std::exp(lq_min + (lq_max - lq_min) * k / steps));
  }
  void carry_fit_to_elastic_packings();
  /// The setup with the fit's elastic_packing_strain (once carry_fit_to_elastic_packings set it).
  CalibrationSetup setup_with_carry_strain() const {
    CalibrationSetup s = opt_.setup;
    s.elastic_packing_strain = o_.elastic_packing_strain;
    return s;
  }
  void fitted_on_elastic_packings();
  void finish_verification();
  bool describe_triaxial_miss();

  const CalibrationTarget& g_;
  const CalibrationOptions& opt_;
  Journal& journal_;
  CalibrationOutcome o_;
  struct FullRun {
    double s;
    ProbeResult result;
    bool every_packing;  // of a probe on all fitting packings, not only the screening ones
  };
  std::vector<FullRun> full_runs_;       // strength probes' runs, for the corrections
  std::vector<ProbeResult> final_runs_;  // strength probes at o_.point
  MicroParameters final_probe_micro_;    // what final_runs_ ran with
  // The fitting side's E r/k_n and nu on the elastic packings (empty: the full runs' alone).
  Statistic fit_elastic_modulus_, fit_elastic_poisson_;
  std::vector<std::uint64_t> fit_elastic_seeds_;
  ElasticCarry fit_carry_;
  double final_k_n_ = 0, final_rho_ = 0;
  double final_scale_c_ = 1, final_scale_t_ = 1;  // stretch corrections of the final probe

  // The micro-parameters that a measured response calls for (k_n from E, R_n from the
  // strengths) break at a slightly different stretch than the probe did: carry the measured
  // strengths over to that stretch with the fitted slopes (a fixed point).
  DimensionlessMacro corrected_response(const DimensionlessMacro& measured, double stretch,
                                        double* k_n, double* rho) const {
    DimensionlessMacro d = measured;
    *k_n = g_.E * opt_.setup.radius / d.modulus;
    const double gc = o_.compressive.coefficients()[2], gt = o_.tensile.coefficients()[2];
    *rho = settle_stretch(g_, stretch, &d, [&](double next, DimensionlessMacro* out) {
      const double z = std::log(next / stretch);
      out->compressive = measured.compressive * std::exp(gc * z);
      out->tensile = measured.tensile * std::exp(gt * z);
    });
    return d;
  }
};

std::vector<ProbeResult> Driver::probe(const MicroParameters& m, ProbeKind kind, int round) {
  return probe_all({m}, kind, round, false).front();
}

// Every (point, packing) pair of the batch goes into one balanced set of runs, so that a batch
// of several points leaves no thread idle between points; the bookkeeping stays in point order.
std::vector<std::vector<ProbeResult>> Driver::probe_all(const std::vector<MicroParameters>& points,
                                                        ProbeKind kind, int round, bool screen) {
  const std::vector<std::uint64_t> seeds(
      opt_.fit_seeds.begin(),
      opt_.fit_seeds.begin() + (screen ? screening_count() : opt_.fit_seeds.size()));
  std::vector<std::vector<ProbeResult>> runs(points.size(), std::vector<ProbeResult>(seeds.size()));
  run_balanced(points.size() * seeds.size(), [&](std::size_t job) {
    const std::size_t j = job / seeds.size(), i = job % seeds.size();
    const MicroParameters& m = points[j];
    ProbeResult& run = runs[j][i];
    run = run_probe(opt_.setup, m, seeds[i], kind, journal_);
#pragma omp critical(calibration_progress)
    say(
        format("%s s=%.4f q=%.3f seed %llu: E r/k_n %.4f, nu %.4f, sigma_c r2/R_n %.4f, "
               "sigma_t r2/R_n %.4f%s (%s %.1f s)",
               kind == ProbeKind::kElastic ? "elastic " : "strength", m.k_T / m.k_n, m.R_T / m.R_n,
               static_cast<unsigned long long>(seeds[i]), run.response.modulus,
               run.response.poisson, run.response.compressive, run.response.tensile,
               off_centre_note(run.off_centre_discs, opt_.setup.discs_per_packing).c_str(),
               run.from_journal ? "journal," : "ran", run.seconds));
  });
  for (std::size_t j = 0; j < points.size(); ++j) record_probe(points[j], kind, round, runs[j]);
  return runs;
}

void Driver::record_probe(const MicroParameters& m, ProbeKind kind, int round,
                          const std::vector<ProbeResult>& runs) {
  const DimensionlessMicro p{m.k_T / m.k_n, m.R_T / m.R_n, m.friction};
  const bool every_packing = runs.size() == opt_.fit_seeds.size();
  for (const auto& r : runs) {
    count_cost(r, kind);
    if (kind == ProbeKind::kStrength) full_runs_.push_back({p.stiffness_ratio, r, every_packing});
  }
  DimensionlessMacro screening_mean;
  if (every_packing && screening())
    screening_mean = mean_of({runs.begin(), runs.begin() + screening_count()});
  o_.probes.push_back({kind, p, mean_of(runs), round, m.R_n / (m.k_n * opt_.setup.radius),
                       static_cast<int>(runs.size()), screening_mean});
}

void Driver::count_cost(const ProbeResult& r, ProbeKind kind) {
  o_.laboratory_tests += kind == ProbeKind::kElastic ? 1 : opt_.setup.tests_per_full_run();
  o_.simulated_tests += r.dem_runs;
  o_.journaled += r.from_journal ? 1 : 0;
  o_.dem_seconds += r.seconds;
  (kind == ProbeKind::kElastic ? o_.elastic_runs : o_.strength_runs) += 1;
}

// The screening packings' draw, measured in pairs: over the strength probes that ran on every
// fitting packing, the ratio of the all-packing means of each strength to the screening
// packings' means. Packing-to-packing scatter is mostly a property of the packing, so the
// ratio carries over to the screening probes nearby. 1 until such a probe exists.
DimensionlessMacro Driver::screening_correction() const {
  if (!screening()) return {1, 0, 1, 1};
  const int all = static_cast<int>(opt_.fit_seeds.size());
  double all_c = 0, screen_c = 0, all_t = 0, screen_t = 0;
  for (const auto& p : o_.probes) {
    if (p.kind != ProbeKind::kStrength || p.packings < all) continue;
    all_c += p.mean.compressive;
    screen_c += p.screening_mean.compressive;
    all_t += p.mean.tensile;
    screen_t += p.screening_mean.tensile;
  }
  if (screen_c == 0.0 || screen_t == 0.0) return {1, 0, 1, 1};
  return {1, 0, all_c / screen_c, all_t / screen_t};
}

void Driver::refit() {
  const DimensionlessMacro draw = screening_correction();
  o_.screening_factor_c = draw.compressive;
  o_.screening_factor_t = draw.tensile;
  std::vector<CurvePoint> nu, modulus, compressive, tensile;
  for (const auto& p : o_.probes) {
    const double s = p.point.stiffness_ratio, q = p.point.strength_ratio;
    const double n = static_cast<double>(p.packings);
    // Weights: typical packing-to-packing scatter of each response, over sqrt(packings).
    if (p.kind == ProbeKind::kElastic) {
      // The screening set's draw in E and nu is corrected below, with the full tests'.
      nu.push_back({s, p.mean.poisson, std::sqrt(n) / 0.005});
      modulus.push_back({s, p.mean.modulus, std::sqrt(n) / (0.02 * p.mean.modulus)});
    } else {
      const double z = std::log(p.stretch / o_.stretch_reference);
      const bool screened = p.packings < static_cast<int>(opt_.fit_seeds.size());
      const double c = p.mean.compressive * (screened ? draw.compressive : 1.0);
      const double t = p.mean.tensile * (screened ? draw.tensile : 1.0);
      compressive.push_back({q, c, std::sqrt(n) / (0.04 * c), z});
      tensile.push_back({q, t, std::sqrt(n) / (0.05 * t), z});
    }
  }
  o_.poisson.fit(nu);
  o_.modulus.fit(modulus);
  o_.compressive.fit(compressive);
  o_.tensile.fit(tensile);
  // Full tests fit E and nu on a window of a failing test; the elastic curves are corrected
  // to them (mean offset of nu, mean factor of E), since those tests are what users run.
  // Once a probe has run on every fitting packing, only such probes count: their offset from
  // curves fitted on the screening packings then holds the screening set's draw as well.
  const bool any_everywhere = std::any_of(full_runs_.begin(), full_runs_.end(),
                                          [](const FullRun& f) { return f.every_packing; });
  double offset = 0.0, factor = 0.0;
  int counted = 0;
  for (const auto& f : full_runs_) {
    if (any_everywhere && !f.every_packing) continue;
    offset += f.result.response.poisson - o_.poisson(f.s);
    factor += f.result.response.modulus / o_.modulus(f.s);
    ++counted;
  }
  if (counted > 0) {
    o_.poisson_offset = offset / counted;
    o_.modulus_factor = factor / counted;
  }
}

void Driver::elastic_phase() {
  o_.point = {0.2, 1.0, g_.friction};
  // A typical E r/k_n over sigma_t r^2/R_n of bonded spheres (docs/scaling.md): the first
  // guess of the breaking stretch, refined by every strength probe.
  o_.stretch_reference = 4.0 * g_.sigma_t / g_.E;
  std::vector<MicroParameters> spread;
  for (double s : {0.05, 0.2, 0.8}) spread.push_back(first_guess({s, 1.0, g_.friction}));
  probe_all(spread, ProbeKind::kElastic, 0, true);
  refit();
  for (int round = 1; round <= opt_.max_elastic_rounds; ++round) {
    const Proposal p = propose(o_, g_, opt_, false);
    const auto runs = probe_all({first_guess(p.point)}, ProbeKind::kElastic, round, true).front();
    refit();
    o_.point = p.point;
    const double miss = std::abs(mean_of(runs).poisson - g_.nu) / g_.tolerance.nu;
    say(format("elastic round %d: s = %.4f gives nu %.4f (target %.4f)", round,
               p.point.stiffness_ratio, mean_of(runs).poisson, g_.nu));
    if (miss <= 0.3 * opt_.acceptance || p.predicted > 1.0) break;
  }
}

// Within 0.1 % in both searched ratios: below what the packings' noise can tell apart.
bool same_point(const DimensionlessMicro& a, const DimensionlessMicro& b) {
  return std::abs(a.stiffness_ratio - b.stiffness_ratio) <= 1e-3 * std::abs(b.stiffness_ratio) &&
         std::abs(a.strength_ratio - b.strength_ratio) <= 1e-3 * std::abs(b.strength_ratio);
}

// Returns true when the proposal met the acceptance on the fitting packings.
bool Driver::strength_phase() {
  const double s = o_.point.stiffness_ratio;
  std::vector<MicroParameters> spread;
  for (double q : {1.0, 3.0}) spread.push_back(first_guess({s, q, g_.friction}));
  probe_all(spread, ProbeKind::kStrength, 0, true);
  refit();
  double best = 1e300;
  const double r = opt_.setup.radius;
  DimensionlessMicro previous{0.0, 0.0, 0.0};
  for (int round = 1; round <= opt_.max_strength_rounds; ++round) {
    const Proposal p = propose(o_, g_, opt_, true);
    // A stalled surrogate (typically pinned at a bound) proposes the point it has just measured;
    // probing it again only redraws the breaking-stretch correction, at a full run per packing.
    if (same_point(p.point, previous)) {
      say(
          format("strength round %d: the surrogate proposes round %d's point again; keeping the "
                 "best point probed",
                 round, round - 1));
      break;
    }
    previous = p.point;
    const MicroParameters m = micro_at(p.point, p.k_n, p.rho);
    const auto runs = probe(m, ProbeKind::kStrength, round);
    refit();
    double k_n = 0.0, rho = 0.0;
    const DimensionlessMacro d = corrected_response(mean_of(runs), m.R_n / (m.k_n * r), &k_n, &rho);
    const Residuals res = residuals(d, k_n, rho, r, g_, true);
    say(
        format("strength round %d: s = %.4f, q = %.3f: residuals/tolerance E %.2f nu %.2f "
               "sigma_c %.2f sigma_t %.2f (surrogate predicted %.2f)",
               round, p.point.stiffness_ratio, p.point.strength_ratio, res.E, res.nu, res.sigma_c,
               res.sigma_t, std::sqrt(p.predicted)));
    if (res.norm2() < best) {
      best = res.norm2();
      o_.point = p.point;
      o_.fit_response = d;
      final_k_n_ = k_n;
      final_rho_ = rho;
      final_runs_ = runs;
      final_probe_micro_ = m;
      final_scale_c_ = d.compressive / mean_of(runs).compressive;
      final_scale_t_ = d.tensile / mean_of(runs).tensile;
    }
    if (res.within(opt_.acceptance)) return true;
    // The surrogate's best point misses the tolerance and the simulation confirms it.
    if (p.predicted > 1.0 && !res.within(1.0)) return false;
  }
  return false;
}

Achieved achieved_from(const std::vector<ProbeResult>& runs, const MicroParameters& m, double r) {
  std::vector<double> E, nu, c, t;
  for (const auto& p : runs) {
    E.push_back(p.response.modulus * m.k_n / r);
    nu.push_back(p.response.poisson);
    c.push_back(p.response.compressive * m.R_n / (r * r));
    t.push_back(p.response.tensile * m.R_n / (r * r));
  }
  return {statistic_of(E), statistic_of(nu), statistic_of(c), statistic_of(t), {}, {}};
}

void Driver::describe_unreachable(const DimensionlessMacro& d, double k_n, double rho) {
  const double r = opt_.setup.radius;
  const Residuals res = residuals(d, k_n, rho, r, g_, true);
  auto note = [&](const char* name, double value, double target, double residual, double tol,
                  bool relative, const char* unit, double scale) {
    if (std::abs(residual) <= 1.0) return;
    const double miss = residual * tol;
    o_.unmet.push_back(
        relative
            ? format("%s: %.4g %s achievable against %.4g %s (%+.1f %%, tolerance %.1f %%)", name,
                     value / scale, unit, target / scale, unit, 100.0 * miss, 100.0 * tol)
            : format("%s: %.4f achievable against %.4f (%+.4f, tolerance %.4f)", name, value,
                     target, miss, tol));
  };
  note("E", d.modulus * k_n / r, g_.E, res.E, g_.tolerance.E, true, "MPa", 1e6);
  note("nu", d.poisson, g_.nu, res.nu, g_.tolerance.nu, false, "", 1);
  note("sigma_c", d.compressive * rho, g_.sigma_c, res.sigma_c, g_.tolerance.sigma_c, true, "MPa",
       1e6);
  note("sigma_t", d.tensile * rho, g_.sigma_t, res.sigma_t, g_.tolerance.sigma_t, true, "MPa", 1e6);
  // The strength ratio is what the plain model cannot stretch: say how far it goes.
  double best_ratio = 0.0, best_q = 1.0;
  for_each_strength_ratio([&](double q) {
    const double ratio = o_.compressive(q) / o_.tensile(q);
    if (ratio > best_ratio) best_ratio = ratio, best_q = q;
  });
  const double target_ratio = g_.sigma_c / g_.sigma_t;
  if (std::abs(d.compressive / d.tensile / target_ratio - 1.0) >
      g_.tolerance.sigma_c + g_.tolerance.sigma_t)
    o_.unmet.push_back(
        format("sigma_c/sigma_t: at most %.2f with this contact model (at R_T/R_n "
               "= %.2f, from the fitted curves) against %.2f",
               best_ratio, best_q, target_ratio));
  if (std::abs(res.nu) > 1.0)
    o_.suggestion = "nu outside the range of k_T/k_n in [" +
                    format("%.3g, %.3g]", opt_.stiffness_ratio_min, opt_.stiffness_ratio_max) +
                    "; a wider packing radius ratio or a different friction changes that range";
  else if (target_ratio > best_ratio)
    o_.suggestion = format(
        "this target's sigma_c/sigma_t of %.2f lies beyond the %.2f that the bonded-sphere "
        "model reaches at this target's E and nu (at R_T/R_n = %.2f, from the fitted curves): "
        "the parameters above are the closest point, the least squares of the relative errors",
        target_ratio, best_ratio, best_q);
  describe_strength_ratio_family();
}

// Where sigma_c/sigma_t hardly changes with q, the compromise of an unreachable target hardly
// depends on q and the packings' noise chooses it: a near-tie the user should know of, since
// R_T is the bonds' shear strength, which cutting loads and these four targets do not see.
void Driver::describe_strength_ratio_family() {
  if (!(opt_.strength_ratio_min < opt_.strength_ratio_max)) return;
  const Surrogate model{&o_};
  const double s = o_.point.stiffness_ratio;
  auto strength_residuals = [&](double q) {
    DimensionlessMacro d{model.modulus(s), model.nu(s), 0, 0};
    const double rho = surrogate_strengths(model, g_, q, &d);
    return residuals(d, g_.E / d.modulus, rho, 1.0, g_, true);  // r = 1: k_n in units of E r
  };
  const Residuals closest = strength_residuals(o_.point.strength_ratio);
  double lo = 0.0, hi = 0.0;
  for_each_strength_ratio([&](double q) {
    const Residuals r = strength_residuals(q);
    if (std::abs(r.sigma_c - closest.sigma_c) > 1.0 || std::abs(r.sigma_t - closest.sigma_t) > 1.0)
      return;
    if (lo == 0.0) lo = q;
    hi = q;
  });
  if (lo == 0.0 || hi < 1.05 * lo) return;
  o_.strength_ratio_family_min = lo;
  o_.strength_ratio_family_max = hi;
  o_.undetermined = format(
      "R_T/R_n is not fixed by these targets: from %.2f to %.2f the fitted curves give sigma_c "
      "and sigma_t within one tolerance of the closest point's (R_T/R_n = %.2f), so the "
      "packings' noise chose it; R_T, the bonds' shear strength, matters for cutting: set "
      "strength_ratio in TARGET.yaml to choose it",
      lo, hi, o_.point.strength_ratio);
  say("undetermined: " + o_.undetermined);
}

// The fit's E and nu come from the full runs on the fitting packings, whose E scatters about
// 2 % a packing: carried to the elastic packings (elastic-only tests with the final probe's
// micro-parameters), their mean sets k_n, and the strengths follow it to the new breaking
// stretch as in the rounds.
void Driver::carry_fit_to_elastic_packings() {
  const auto seeds = elastic_seeds_for(opt_.setup, opt_.fit_seeds, opt_.verify_seeds).fitting;
  if (seeds.size() <= opt_.fit_seeds.size() || final_runs_.empty()) return;
  const DimensionlessMacro full = mean_of(final_runs_);
  const MicroParameters& m = final_probe_micro_;
  const double r = opt_.setup.radius;
  // The fit's own sigma_c / E (dimensionless: sigma_c r^2/R_n over E r/k_n, times R_n/(k_n r)).
  o_.elastic_packing_strain = 0.4 * full.compressive / full.modulus * (m.R_n / (m.k_n * r));
  const auto elastic = run_elastic_probes(elastic_packing_setup(setup_with_carry_strain()),
                                          final_probe_micro_, seeds, journal_);
  std::vector<double> full_E, full_nu, elastic_E, elastic_nu;
  for (const auto& r : final_runs_) {
    full_E.push_back(r.response.modulus);
    full_nu.push_back(r.response.poisson);
  }
  for (const auto& r : elastic) {
    elastic_E.push_back(r.response.modulus);
    elastic_nu.push_back(r.response.poisson);
    count_cost(r, ProbeKind::kElastic);
  }
  fit_carry_ = carry_to_elastic_packings(full_E, full_nu, elastic_E, elastic_nu,
                                         &fit_elastic_modulus_, &fit_elastic_poisson_);
  fit_elastic_seeds_ = seeds;
  DimensionlessMacro measured = full;
  measured.modulus = fit_elastic_modulus_.mean;
  measured.poisson = fit_elastic_poisson_.mean;
  o_.fit_response = corrected_response(measured, m.R_n / (m.k_n * r), &final_k_n_, &final_rho_);
  final_scale_c_ = o_.fit_response.compressive / full.compressive;
  final_scale_t_ = o_.fit_response.tensile / full.tensile;
  say(
      format("fitting E and nu on %zu packings (elastic-only beyond the %zu full, to a strain of "
             "%.3g %%): E r/k_n %.4f against %.4f on the full runs, nu %.4f against %.4f",
             seeds.size(), final_runs_.size(), 100.0 * o_.elastic_packing_strain, measured.modulus,
             full.modulus, measured.poisson, full.poisson));
}

// The fitted E and ν are the elastic packings' carried values at the result's k_n; the full
// tests' own values are kept beside them.
void Driver::fitted_on_elastic_packings() {
  const double r = opt_.setup.radius;
  std::vector<double> E;
  for (double v : fit_elastic_modulus_.values) E.push_back(v * o_.micro.k_n / r);
  o_.fitted.E = statistic_of(E);
  o_.fitted.nu = fit_elastic_poisson_;
  std::vector<double> full_E, full_nu;
  for (const auto& run : final_runs_) {
    full_E.push_back(run.response.modulus * o_.micro.k_n / r);
    full_nu.push_back(run.response.poisson);
  }
  o_.fitted.elastic = {fit_carry_, fit_elastic_seeds_, full_E, full_nu};
}

void Driver::finish_verification() {
  int runs = 0;
  double seconds = 0.0;
  const std::size_t reused_before = journal_.reused();
  const auto elastic = elastic_seeds_for(opt_.setup, opt_.fit_seeds, opt_.verify_seeds);
  o_.verified = verify(setup_with_carry_strain(), o_.micro, opt_.verify_seeds, journal_, &runs,
                       &seconds, opt_.progress, opt_.output_dir, elastic.verification);
  o_.verify_runs = static_cast<int>(opt_.verify_seeds.size());
  o_.laboratory_tests += opt_.setup.tests_per_verification() * o_.verify_runs;
  if (!o_.verified.elastic.seeds.empty()) {
    const int extra = static_cast<int>(elastic.verification.size());
    o_.elastic_runs += extra;
    o_.laboratory_tests += extra;
  }
  o_.simulated_tests += runs;
  o_.journaled += static_cast<int>(journal_.reused() - reused_before);
  o_.dem_seconds += seconds;
  o_.error_E = o_.verified.E.mean / g_.E - 1.0;
  o_.error_nu = o_.verified.nu.mean - g_.nu;
  o_.error_sigma_c = o_.verified.sigma_c.mean / g_.sigma_c - 1.0;
  o_.error_sigma_t = o_.verified.sigma_t.mean / g_.sigma_t - 1.0;
  if (g_.triaxial.active()) o_.error_sigma_1 = o_.verified.sigma_1.mean / g_.triaxial.sigma_1 - 1.0;
}

// The fit holds friction and rolling resistance at the target file's values, and they set the
// confined strength (docs/calibration.md, "Triaxial target"): a miss is reported with the
// direction to move them, and the four-property point is kept.
bool Driver::describe_triaxial_miss() {
  const TriaxialTarget& t = g_.triaxial;
  if (!t.active() || std::abs(o_.error_sigma_1) <= g_.tolerance.sigma_1) return false;
  // The confinement gain (sigma_1 - sigma_c) / sigma_3 is scale-free: it says whether the rock
  // gains too much or too little from confinement, whatever its sigma_c.
  const double gain = (o_.verified.sigma_1.mean - o_.verified.sigma_c.mean) / t.sigma_3;
  const double target_gain = (t.sigma_1 - g_.sigma_c) / t.sigma_3;
  const bool too_strong = gain > target_gain;
  o_.unmet.push_back(format(
      "sigma_1 at sigma_3 = %.4g MPa: %.4g MPa verified against %.4g MPa (%+.1f %%, tolerance "
      "%.1f %%); confinement gain (sigma_1 - sigma_c)/sigma_3 %.3g against %.3g, Hoek-Brown m "
      "%.3g against %.3g; friction, rolling_friction and bond_gap, which set it, are not searched",
      t.sigma_3 / 1e6, o_.verified.sigma_1.mean / 1e6, t.sigma_1 / 1e6, 100.0 * o_.error_sigma_1,
      100.0 * g_.tolerance.sigma_1, gain, target_gain,
      hoek_brown_m(o_.verified.sigma_c.mean, t.sigma_3, o_.verified.sigma_1.mean),
      hoek_brown_m(g_.sigma_c, t.sigma_3, t.sigma_1)));
  std::string option = std::string(too_strong ? "lower" : "raise") +
                       " friction or rolling_friction in TARGET.yaml and calibrate again: they "
                       "move the confinement gain, and sigma_c/sigma_t and nu with it";
  option += " (docs/calibration.md, \"Triaxial target\")";
  o_.suggestion = o_.suggestion.empty() ? option : o_.suggestion + "; " + option;
  return true;
}

CalibrationOutcome Driver::run() {
  elastic_phase();
  const bool accepted = strength_phase();
  carry_fit_to_elastic_packings();
  const double r = opt_.setup.radius;
  const DimensionlessMacro& d = o_.fit_response;
  const double k_n = final_k_n_, rho = final_rho_;
  o_.micro = micro_at(o_.point, k_n, rho);
  o_.stretch = o_.micro.R_n / (o_.micro.k_n * r);
  auto corrected = final_runs_;
  for (auto& run : corrected) {
    run.response.compressive *= final_scale_c_;
    run.response.tensile *= final_scale_t_;
  }
  o_.fitted = achieved_from(corrected, o_.micro, r);
  if (!fit_elastic_seeds_.empty()) fitted_on_elastic_packings();
  if (!accepted) describe_unreachable(d, k_n, rho);
  finish_verification();
  const bool triaxial_missed = describe_triaxial_miss();
  const bool within = within_tolerance(g_, o_.verified);
  o_.status = (!accepted && !o_.unmet.empty()) || triaxial_missed ? CalibrationStatus::kUnreachable
              : within                                            ? CalibrationStatus::kCalibrated
                                                                  : CalibrationStatus::kUnverified;
  return o_;
}

}  // namespace

Statistic statistic_of(const std::vector<double>& values) {
  Statistic s;
  s.values = values;
  s.n = static_cast<int>(values.size());
  if (values.empty()) return s;
  for (double v : values) s.mean += v / s.n;
  if (s.n > 1) {
    double sum = 0.0;
    for (double v : values) sum += square(v - s.mean);
    s.std = std::sqrt(sum / (s.n - 1));
  }
  return s;
}

bool within_tolerance(const CalibrationTarget& g, const Achieved& a) {
  if (g.triaxial.active() && !(a.sigma_1.n > 0 && std::abs(a.sigma_1.mean / g.triaxial.sigma_1 -
                                                           1.0) <= g.tolerance.sigma_1))
    return false;
  return std::abs(a.E.mean / g.E - 1.0) <= g.tolerance.E &&
         std::abs(a.nu.mean - g.nu) <= g.tolerance.nu &&
         std::abs(a.sigma_c.mean / g.sigma_c - 1.0) <= g.tolerance.sigma_c &&
         std::abs(a.sigma_t.mean / g.sigma_t - 1.0) <= g.tolerance.sigma_t;
}

const char* status_name(CalibrationStatus s) {
  switch (s) {
    case CalibrationStatus::kCalibrated:
      return "calibrated";
    case CalibrationStatus::kUnreachable:
      return "unreachable";
    case CalibrationStatus::kUnverified:
      return "unverified";
  }
  return "unverified";
}

Achieved verify(const CalibrationSetup& setup, const MicroParameters& micro,
                const std::vector<std::uint64_t>& seeds, Journal& journal, int* runs,
                double* seconds, const std::function<void(const std::string&)>& progress,
                const std::string& output_dir, const std::vector<std::uint64_t>& elastic_seeds) {
  std::vector<VerificationResult> results(seeds.size());
  run_balanced(seeds.size(), [&](std::size_t i) {
    const std::string stem =
        output_dir.empty() ? "" : output_dir + "/seed" + std::to_string(seeds[i]);
    results[i] = run_verification(setup, micro, seeds[i], journal, stem);
#pragma omp critical(calibration_progress)
    if (progress) {
      const VerificationResult& v = results[i];
      const std::string confined =
          setup.confining_stress > 0.0 ? format(", sigma_1 %.2f MPa", v.sigma_1 / 1e6) : "";
      progress(
          format("verify   seed %llu: E %.1f MPa, nu %.4f, sigma_c %.2f MPa, sigma_t %.2f "
                 "MPa%s%s (%s %.1f s)",
                 static_cast<unsigned long long>(seeds[i]), v.E / 1e6, v.nu, v.sigma_c / 1e6,
                 v.sigma_t / 1e6, confined.c_str(),
                 off_centre_note(v.off_centre_discs, setup.discs_per_packing).c_str(),
                 v.from_journal() ? "journal," : "ran", v.seconds));
    }
  });
  std::vector<double> E, nu, c, t, confined;
  for (const auto& r : results) {
    E.push_back(r.E);
    nu.push_back(r.nu);
    c.push_back(r.sigma_c);
    t.push_back(r.sigma_t);
    if (setup.confining_stress > 0.0) confined.push_back(r.sigma_1);
    if (runs) *runs += r.tests_run;
    if (seconds) *seconds += r.seconds;
  }
  Achieved a{statistic_of(E), statistic_of(nu),       statistic_of(c),
             statistic_of(t), statistic_of(confined), {}};
  if (elastic_seeds.size() > seeds.size()) {
    const auto elastic =
        run_elastic_probes(elastic_packing_setup(setup), micro, elastic_seeds, journal);
    std::vector<double> elastic_E, elastic_nu;
    for (const auto& p : elastic) {
      elastic_E.push_back(p.response.modulus * micro.k_n / setup.radius);
      elastic_nu.push_back(p.response.poisson);
      if (runs) *runs += p.dem_runs;
      if (seconds) *seconds += p.seconds;
    }
    const ElasticCarry carry = carry_to_elastic_packings(E, nu, elastic_E, elastic_nu, &a.E, &a.nu);
    a.elastic = {carry, elastic_seeds, E, nu};
    if (progress)
      progress(
          format("verify   E and nu on %zu packings (elastic-only beyond the %zu full): E "
                 "%.1f MPa, nu %.4f (full to elastic: E x %.4f, nu %+.4f)",
                 elastic_seeds.size(), seeds.size(), a.E.mean / 1e6, a.nu.mean,
                 carry.modulus_factor, carry.poisson_offset));
  }
  return a;
}

ElasticSeeds elastic_seeds_for(const CalibrationSetup& setup,
                               const std::vector<std::uint64_t>& fit_seeds,
                               const std::vector<std::uint64_t>& verify_seeds) {
  ElasticSeeds e;
  e.fitting = elastic_seeds(fit_seeds, setup.elastic_packings, verify_seeds);
  e.verification = elastic_seeds(verify_seeds, setup.elastic_packings, e.fitting);
  return e;
}

double elastic_strain_for(const CalibrationTarget& target) {
  return 0.4 * target.sigma_c / target.E;
}

CalibrationOptions options_for(const CalibrationTarget& t) {
  CalibrationOptions o;
  CalibrationSetup& s = o.setup;
  s.resolution = t.resolution > 0 ? t.resolution : kDefaultResolution;
  s.radius = t.radius > 0 ? t.radius : kDefaultDiameter / (2.0 * s.resolution);
  s.radius_ratio = t.radius_ratio;
  s.density = t.density;
  s.bond_gap = t.bond_gap;
  s.slit_fraction = t.slit_fraction;
  s.rolling_friction = t.rolling_friction;
  s.discs_per_packing = t.discs_per_packing;
  s.elastic_packings = t.elastic_packings;
  if (t.dimensionless_rate > 0) s.dimensionless_rate = t.dimensionless_rate;
  s.time_step_estimate = t.time_step_estimate;
  s.confining_stress = t.triaxial.sigma_3;
  o.fit_seeds = t.seeds;
  o.screening_packings = t.screening_packings;
  o.verify_seeds = t.verification_seeds;
  return o;
}

CalibrationOutcome calibrate(const CalibrationTarget& target, const CalibrationOptions& options,
                             Journal& journal) {
  CalibrationOptions filled = options;
  if (target.strength_ratio > 0.0)
    filled.strength_ratio_min = filled.strength_ratio_max = target.strength_ratio;
  if (!(filled.setup.elastic_strain > 0.0))
    filled.setup.elastic_strain = elastic_strain_for(target);
  return Driver(target, filled, journal).run();
}

}  // namespace rockdem::calibrate
