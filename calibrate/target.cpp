#include "calibrate/target.hpp"

#include <cstdio>
#include <stdexcept>
#include <utility>

#include "calibrate/calibration.hpp"
#include "calibrate/calibration_setup.hpp"
#include "calibrate/hoek_brown.hpp"
#include "calibrate/lab_config.hpp"

namespace rockdem::calibrate {

namespace {

/// Every disc of a packing seed must itself be a valid packing seed (a verification writes
/// each disc's config with its seed), and no verification disc may be a fitting packing.
void check_disc_seeds(const io::ConfigNode& root, const CalibrationTarget& t) {
  for (const auto& [key, seeds] :
       {std::pair{"seeds", &t.seeds}, std::pair{"verification_seeds", &t.verification_seeds}})
    if (const std::string bad = disc_packing_out_of_range(*seeds, t.discs_per_packing);
        !bad.empty())
      root.fail(key, bad);
  const std::string shared = shared_packing(t.seeds, t.verification_seeds, t.discs_per_packing);
  if (!shared.empty())
    root.fail("verification_seeds", shared + "; verification needs fresh packings");
}

/// The elastic packings continue each side's seeds; they must stay valid packing seeds too.
void check_elastic_seeds(const io::ConfigNode& root, const CalibrationTarget& t) {
  CalibrationSetup setup;
  setup.elastic_packings = t.elastic_packings;
  try {
    elastic_seeds_for(setup, t.seeds, t.verification_seeds);
  } catch (const std::invalid_argument&) {
    root.fail("elastic_packings", std::to_string(t.elastic_packings) +
                                      " packings a side run past the largest packing seed (" +
                                      std::to_string(kMaxPackingSeed) +
                                      ") after the seeds; choose smaller seeds or fewer packings");
  }
}

// `triaxial: {sigma_3: 5 MPa, sigma_1: 169 MPa}` or `{sigma_3: 5 MPa, hoek_brown_m: 17}`.
TriaxialTarget read_triaxial(const io::ConfigNode& root, double sigma_c) {
  using io::Range;
  namespace dim = io::dim;
  TriaxialTarget t;
  if (!root.has("triaxial")) return t;
  const io::ConfigNode n = root.section("triaxial");
  n.allow_keys({"sigma_3", "sigma_1", "hoek_brown_m"});
  if (!n.has("sigma_3")) n.fail("sigma_3", "is missing: the confining stress, e.g. 5 MPa");
  t.sigma_3 = n.quantity("sigma_3", dim::kPressure, Range{0.0, sigma_c, true, false});
  if (n.has("sigma_1") == n.has("hoek_brown_m"))
    n.fail("sigma_1", "give exactly one of sigma_1 (the peak axial stress) or hoek_brown_m");
  if (n.has("hoek_brown_m")) {
    t.hoek_brown_m = n.number("hoek_brown_m", Range{0.0, 100.0, true, false});
    t.sigma_1 = hoek_brown_sigma_1(sigma_c, t.sigma_3, t.hoek_brown_m);
  } else {
    t.sigma_1 = n.quantity("sigma_1", dim::kPressure, Range::positive());
    // Below sigma_c + sigma_3 the confinement would weaken the rock: Hoek-Brown with m <= 0.
    if (t.sigma_1 <= sigma_c + t.sigma_3) {
      char bound[64];
      std::snprintf(bound, sizeof bound, "%.6g MPa", (sigma_c + t.sigma_3) / 1e6);
      n.fail("sigma_1", std::string("must exceed target.sigma_c + sigma_3 = ") + bound +
                            " (a confined rock is stronger; Hoek-Brown m > 0)");
    }
  }
  return t;
}

}  // namespace

CalibrationTarget read_target(const io::ConfigNode& root) {
  using io::Range;
  namespace dim = io::dim;
  root.allow_keys({"rock",
                   "target",
                   "density",
                   "radius",
                   "resolution",
                   "radius_ratio",
                   "friction",
                   "bond_gap",
                   "slit_fraction",
                   "rolling_friction",
                   "discs_per_packing",
                   "elastic_packings",
                   "dimensionless_rate",
                   "strength_ratio",
                   "triaxial",
                   "tolerance",
                   "seeds",
                   "screening_packings",
                   "verification_seeds",
                   "time_step_estimate"});
  CalibrationTarget t;
  t.source = root.file();
  t.rock = root.text("rock", {}, "rock");
  if (!root.has("target")) root.fail("target", "is missing (E, nu, sigma_c, sigma_t)");
  const io::ConfigNode target = root.section("target");
  target.allow_keys({"E", "nu", "sigma_c", "sigma_t"});
  t.E = target.quantity("E", dim::kPressure, Range::positive());
  t.nu = target.number("nu", Range::open(0.0, 0.5));
  t.sigma_c = target.quantity("sigma_c", dim::kPressure, Range::positive());
  t.sigma_t = target.quantity("sigma_t", dim::kPressure, Range::positive());
  if (t.sigma_t >= t.sigma_c)
    target.fail("sigma_t", "must be below target.sigma_c (rocks are weaker in tension)");
  t.density = root.quantity("density", dim::kDensity, Range::positive());
  if (root.has("radius")) t.radius = root.quantity("radius", dim::kLength, Range::positive());
  if (root.has("resolution")) t.resolution = root.number("resolution", Range::closed(8.0, 200.0));
  t.radius_ratio = root.number("radius_ratio", Range::closed(1.0, 10.0), 1.5);
  t.friction = root.number("friction", Range::closed(0.0, 10.0), 0.5);
  t.bond_gap = root.number("bond_gap", Range::closed(0.0, 1.0), 0.1);
  t.slit_fraction = root.number("slit_fraction", slit_fraction_range(), 0.0);
  t.rolling_friction = root.number("rolling_friction", Range::closed(0.0, 10.0), 0.0);
  t.discs_per_packing = static_cast<int>(root.integer("discs_per_packing", 1, 64, 1));
  t.elastic_packings = static_cast<int>(
      root.integer("elastic_packings", 0, kMaxElasticPackings, kDefaultElasticPackings));
  if (root.has("dimensionless_rate"))
    t.dimensionless_rate = root.number("dimensionless_rate",
                                       Range::closed(kMinDimensionlessRate, kMaxDimensionlessRate));
  t.time_step_estimate = kernel::parse_time_step_estimate(
      root.text("time_step_estimate", {"spectral", "element"}, "spectral"));
  if (root.has("strength_ratio"))
    t.strength_ratio = root.number("strength_ratio", Range::closed(1.0, 8.0));
  t.triaxial = read_triaxial(root, t.sigma_c);
  const io::ConfigNode tolerance = root.section("tolerance");
  tolerance.allow_keys({"E", "nu", "sigma_c", "sigma_t", "sigma_1"});
  t.tolerance.E = tolerance.number("E", Range::open(0.0, 1.0), 0.02);
  t.tolerance.nu = tolerance.number("nu", Range::open(0.0, 0.5), 0.01);
  t.tolerance.sigma_c = tolerance.number("sigma_c", Range::open(0.0, 1.0), 0.03);
  t.tolerance.sigma_t = tolerance.number("sigma_t", Range::open(0.0, 1.0), 0.03);
  if (tolerance.has("sigma_1") && !t.triaxial.active())
    tolerance.fail("sigma_1", "applies to a triaxial target, and there is none");
  t.tolerance.sigma_1 = tolerance.number("sigma_1", Range::open(0.0, 1.0), 0.05);
  t.seeds.clear();
  for (long s : root.integer_list("seeds", 0, kMaxPackingSeed, {1, 2, 3}))
    t.seeds.push_back(static_cast<std::uint64_t>(s));
  t.verification_seeds.clear();
  for (long s : root.integer_list("verification_seeds", 0, kMaxPackingSeed, {1001, 1002, 1003}))
    t.verification_seeds.push_back(static_cast<std::uint64_t>(s));
  // Four packings put the elastic probes' nu within a quarter of its tolerance of a larger
  // set's mean (docs/calibration.md, "Screening"), so from eight seeds on they screen unless
  // the file says otherwise; the rounds and the verification still run on every packing.
  const long seeds = static_cast<long>(t.seeds.size());
  const long screening_default = seeds >= kScreeningFrom ? kScreeningDefault : 0;
  if (root.has("screening_packings"))
    t.screening_packings =
        static_cast<int>(root.integer("screening_packings", 1, seeds, screening_default));
  else
    t.screening_packings = static_cast<int>(screening_default);
  check_disc_seeds(root, t);
  check_elastic_seeds(root, t);
  return t;
}

}  // namespace rockdem::calibrate
