#include "calibrate/probe.hpp"

#include <cstdio>
#include <stdexcept>

#include "calibrate/lab_brazilian.hpp"
#include "calibrate/lab_report.hpp"
#include "calibrate/lab_triaxial.hpp"
#include "calibrate/lab_ucs.hpp"

namespace rockdem::calibrate {

std::string probe_key(const CalibrationSetup& s, const MicroParameters& m, std::uint64_t seed,
                      ProbeKind kind) {
  const DimensionlessMicro p{m.k_T / m.k_n, m.R_T / m.R_n, m.friction};
  char key[640];
  std::snprintf(key, sizeof key,
                "%s s=%.17g q=%.17g mu=%.17g seed=%llu res=%.17g rr=%.17g gap=%.17g "
                "damp=%.17g safety=%.17g rate=%.17g approach=%.17g stop=%.17g strain=%.17g r=%.17g "
                "rho=%.17g k_n=%.17g R_n=%.17g kernel=%d",
                kind == ProbeKind::kElastic ? "elastic" : "strength", p.stiffness_ratio,
                p.strength_ratio, p.friction, static_cast<unsigned long long>(seed), s.resolution,
                s.radius_ratio, s.bond_gap, s.local_damping, s.time_step_safety, rate_for(s, kind),
                s.approach_factor, s.stop_fraction,
                kind == ProbeKind::kElastic ? s.elastic_strain : 0.0, s.radius, s.density, m.k_n,
                m.R_n, kernel::kResultsRevision);
  std::string k = key;
  // Runs of the older control keep their keys, so that such journals stay valid.
  if (s.control == LoadingControl::kRamp) k += " control=ramp";
  if (s.time_step_estimate != kernel::TimeStepEstimate::kElement)
    k += std::string(" estimate=") + kernel::time_step_estimate_name(s.time_step_estimate);
  // Only the model options' own runs carry them, so the plain model's journals stay valid.
  if (s.slit_fraction > 0.0 || s.rolling_friction > 0.0) {
    std::snprintf(key, sizeof key, " slit=%.17g roll=%.17g", s.slit_fraction, s.rolling_friction);
    k += key;
  }
  if (s.discs_per_packing > 1 && kind != ProbeKind::kElastic)
    k += " discs=" + std::to_string(s.discs_per_packing);
  return k;
}

namespace {

struct DiscMean {
  /// A packing's sigma_t [Pa]: the mean of its discs that split from their centre, so that a
  /// disc that crushed under its flats or cracked off-centre is left out beside one that
  /// split; where none did (always so for a flagged disc with one disc per packing), the mean
  /// of all of them, which is how the rock behaves at these parameters, and the count says so.
  /// The fit and the verification take the same rule, so that a round trip stays one.
  double sigma_t = 0;
  int off_centre = 0;  ///< discs that did not split from their centre
  double seconds = 0, steps = 0;
};

// The setup's Brazilian discs of packing `seed`; with an output stem, each disc's result goes
// to STEM_brazilian.yaml (disc 1) or STEM_brazilian_discK.yaml.
DiscMean run_discs(const CalibrationSetup& s, const MicroParameters& m, std::uint64_t seed,
                   ProbeKind kind, const std::string& output_stem) {
  DiscMean out;
  double split = 0.0, all = 0.0;
  for (int k = 0; k < s.discs_per_packing; ++k) {
    LabConfig config = lab_config_for(s, m, disc_seed(seed, k), LabTest::kBrazilian, kind);
    const LabResult disc = run_brazilian(config);
    if (disc.centre_split)
      split += disc.sigma_t;
    else
      ++out.off_centre;
    all += disc.sigma_t;
    out.seconds += disc.wall_seconds + disc.setup_seconds;
    out.steps += static_cast<double>(disc.steps);
    if (!output_stem.empty()) {
      config.output.plot = true;
      const std::string name =
          k == 0 ? "_brazilian.yaml" : "_brazilian_disc" + std::to_string(k + 1) + ".yaml";
      write_lab_result(output_stem + name, config, disc, {"<calibration>", 1, "", {}});
    }
  }
  const int centred = s.discs_per_packing - out.off_centre;
  out.sigma_t = centred > 0 ? split / centred : all / s.discs_per_packing;
  return out;
}

}  // namespace

ProbeResult run_probe(const CalibrationSetup& s, const MicroParameters& m, std::uint64_t seed,
                      ProbeKind kind, Journal& journal) {
  if (kind == ProbeKind::kVerify) throw std::logic_error("run_probe: verification is not a probe");
  const std::string key = probe_key(s, m, seed, kind);
  ProbeResult out;
  if (const auto v = journal.find(key); v && v->size() == 7) {
    out.response = {(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
    out.seconds = (*v)[4];
    out.steps = (*v)[5];
    out.off_centre_discs = static_cast<int>((*v)[6]);
    out.from_journal = true;
    return out;
  }
  const LabResult ucs = run_ucs(lab_config_for(s, m, seed, LabTest::kUcs, kind));
  out.seconds = ucs.wall_seconds + ucs.setup_seconds;
  out.steps = static_cast<double>(ucs.steps);
  out.dem_runs = 1;
  double sigma_t = 0.0;
  if (kind == ProbeKind::kStrength) {
    const DiscMean discs = run_discs(s, m, seed, kind, "");
    sigma_t = discs.sigma_t;
    out.off_centre_discs = discs.off_centre;
    out.seconds += discs.seconds;
    out.steps += discs.steps;
    out.dem_runs = s.tests_per_full_run();
  }
  const double sigma_c = kind == ProbeKind::kStrength ? ucs.sigma_c : 0.0;
  out.response = to_dimensionless(ucs.E, ucs.nu, sigma_c, sigma_t, m.k_n, m.R_n, s.radius);
  journal.record(key, {out.response.modulus, out.response.poisson, out.response.compressive,
                       out.response.tensile, out.seconds, out.steps,
                       static_cast<double>(out.off_centre_discs)});
  return out;
}

}  // namespace rockdem::calibrate

namespace rockdem::calibrate {

namespace {

// The lab test `test` of a verification run, its result written next to the stem if any.
LabResult run_verification_test(const CalibrationSetup& s, const MicroParameters& m,
                                std::uint64_t seed, LabTest test, const std::string& output_stem) {
  LabConfig config = lab_config_for(s, m, seed, test, ProbeKind::kVerify);
  const LabResult result = test == LabTest::kUcs ? run_ucs(config) : run_triaxial(config);
  if (!output_stem.empty()) {
    config.output.plot = true;
    write_lab_result(output_stem + "_" + lab_test_name(test) + ".yaml", config, result,
                     {"<calibration>", 1, "", {}});
  }
  return result;
}

// The triaxial test has its own journal entry, so that adding a triaxial target to a finished
// calibration runs only the confined prisms.
void run_verification_triaxial(const CalibrationSetup& s, const MicroParameters& m,
                               std::uint64_t seed, Journal& journal, const std::string& output_stem,
                               VerificationResult& out) {
  char extra[96];
  std::snprintf(extra, sizeof extra, " sigma_3=%.17g stop=%.17g", s.confining_stress,
                s.triaxial_stop_fraction);
  const std::string key =
      "triaxial" + probe_key(s, m, seed, ProbeKind::kStrength).substr(8) + extra;
  if (const auto v = journal.find(key); v && v->size() == 2) {
    out.sigma_1 = (*v)[0];
    out.seconds += (*v)[1];
    return;
  }
  const LabResult confined = run_verification_test(s, m, seed, LabTest::kTriaxial, output_stem);
  out.sigma_1 = confined.sigma_1;
  const double seconds = confined.wall_seconds + confined.setup_seconds;
  out.seconds += seconds;
  out.tests_run += 1;
  journal.record(key, {out.sigma_1, seconds});
}

}  // namespace

VerificationResult run_verification(const CalibrationSetup& s, const MicroParameters& m,
                                    std::uint64_t seed, Journal& journal,
                                    const std::string& output_stem) {
  const std::string key = "verify" + probe_key(s, m, seed, ProbeKind::kStrength).substr(8);
  VerificationResult out;
  if (const auto v = journal.find(key); v && v->size() == 6) {
    out = {(*v)[0], (*v)[1], (*v)[2], (*v)[3], 0.0, (*v)[4], 0};
    out.off_centre_discs = static_cast<int>((*v)[5]);
  } else {
    const LabResult ucs = run_verification_test(s, m, seed, LabTest::kUcs, output_stem);
    const DiscMean discs = run_discs(s, m, seed, ProbeKind::kVerify, output_stem);
    out = {ucs.E,
           ucs.nu,
           ucs.sigma_c,
           discs.sigma_t,
           0.0,
           ucs.wall_seconds + ucs.setup_seconds + discs.seconds,
           s.tests_per_full_run()};
    out.off_centre_discs = discs.off_centre;
    journal.record(key, {out.E, out.nu, out.sigma_c, out.sigma_t, out.seconds,
                         static_cast<double>(out.off_centre_discs)});
  }
  if (s.confining_stress > 0.0) run_verification_triaxial(s, m, seed, journal, output_stem, out);
  return out;
}

}  // namespace rockdem::calibrate
