#include "calibrate/verification_noise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rockdem::calibrate {
namespace {

double square(double x) { return x * x; }

template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

// What resolves the property: more packings on both sides, which for E and ν can be cheap
// elastic-only ones; for σt also more discs per packing.
std::string remedy(const NoiseCheck& c, const std::string& key, int discs_per_packing) {
  const bool elastic = key == "E" || key == "nu";
  std::string r = format(
      "two standard errors fit the tolerance with %d fitting and %d verification packings "
      "(%s in TARGET.yaml)",
      c.packings_needed, c.packings_needed,
      elastic ? "elastic_packings, elastic-only tests at a fifth to a third of a full run,"
              : "seeds, verification_seeds");
  if (key == "sigma_t")
    r += format(" or fewer with more Brazilian discs per packing (discs_per_packing, now %d)",
                discs_per_packing);
  return r;
}

}  // namespace

NoiseCheck noise_check(const Statistic& fitted, const Statistic& verified, double target,
                       double tolerance, bool relative, const Statistic* more_scatter) {
  NoiseCheck c;
  const double scale = relative ? target : 1.0;
  c.error = relative ? verified.mean / target - 1.0 : verified.mean - target;
  c.fit_packings = fitted.n;
  c.verify_packings = verified.n;
  // Pooled over the sides that measured a scatter; the fitting side may hold only its count.
  double sum = 0.0;
  int dof = 0;
  for (const Statistic* s : {&fitted, &verified, more_scatter})
    if (s && s->n > 1 && static_cast<int>(s->values.size()) == s->n) {
      sum += (s->n - 1) * square(s->std / scale);
      dof += s->n - 1;
    }
  if (dof == 0 || fitted.n < 1 || verified.n < 1) return c;
  c.estimated = true;
  c.scatter = std::sqrt(sum / dof);
  c.std_error = c.scatter * std::sqrt(1.0 / fitted.n + 1.0 / verified.n);
  // n packings on each side: 2 s sqrt(2/n) <= tolerance, and at least two for a scatter.
  c.packings_needed =
      std::max(2, static_cast<int>(std::ceil(8.0 * square(c.scatter / tolerance) - 1e-9)));
  return c;
}

AchievedNoise achieved_noise(const CalibrationTarget& g, const Achieved& fitted,
                             const Achieved& verified, const Achieved* more) {
  const TargetTolerance& t = g.tolerance;
  return {noise_check(fitted.E, verified.E, g.E, t.E, true, more ? &more->E : nullptr),
          noise_check(fitted.nu, verified.nu, g.nu, t.nu, false, more ? &more->nu : nullptr),
          noise_check(fitted.sigma_c, verified.sigma_c, g.sigma_c, t.sigma_c, true,
                      more ? &more->sigma_c : nullptr),
          noise_check(fitted.sigma_t, verified.sigma_t, g.sigma_t, t.sigma_t, true,
                      more ? &more->sigma_t : nullptr)};
}

std::array<NoiseRow, 4> noise_rows(const CalibrationTarget& g, const AchievedNoise& n) {
  const TargetTolerance& t = g.tolerance;
  return {NoiseRow{"E", "E", &n.E, t.E, true}, NoiseRow{"nu", "ν", &n.nu, t.nu, false},
          NoiseRow{"sigma_c", "σc", &n.sigma_c, t.sigma_c, true},
          NoiseRow{"sigma_t", "σt", &n.sigma_t, t.sigma_t, true}};
}

std::vector<std::string> noise_lines(const CalibrationTarget& g, const AchievedNoise& noise,
                                     int discs_per_packing) {
  std::vector<std::string> lines;
  for (const auto& [name, symbol, c, tol, relative] : noise_rows(g, noise)) {
    const bool missed = std::abs(c->error) > tol;
    if (!c->estimated || (!missed && c->resolves(tol))) continue;
    const double u = relative ? 100.0 : 1.0;
    std::string line = format(
        relative ? "noise: %s %+.2f %% is %.1f standard errors of %.2f %% (scatter %.2f %% per "
                   "packing; %d fitting, %d verification packings); "
                 : "noise: %s %+.4f is %.1f standard errors of %.4f (scatter %.4f per packing; "
                   "%d fitting, %d verification packings); ",
        name, u * c->error, c->z(), u * c->std_error, u * c->scatter, c->fit_packings,
        c->verify_packings);
    if (missed)
      line += std::abs(c->z()) < 2.0 ? "the miss is within the packings' noise; "
                                     : "the miss is beyond the packings' noise; ";
    if (!c->resolves(tol)) {
      line += format("these packings cannot resolve the %s tolerance: ",
                     relative ? format("%g %%", 100.0 * tol).c_str() : format("%g", tol).c_str());
      line += remedy(*c, name, discs_per_packing);
    } else {
      line += "these packings resolve the tolerance";
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace rockdem::calibrate
