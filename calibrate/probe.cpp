#include "calibrate/probe.hpp"

#include <cstdio>
#include <stdexcept>

#include "calibrate/lab_brazilian.hpp"
#include "calibrate/lab_report.hpp"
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
  // Only the model options' own runs carry them, so the plain model's journals stay valid.
  if (s.slit_fraction > 0.0 || s.rolling_friction > 0.0) {
    std::snprintf(key, sizeof key, " slit=%.17g roll=%.17g", s.slit_fraction, s.rolling_friction);
    k += key;
  }
  return k;
}

ProbeResult run_probe(const CalibrationSetup& s, const MicroParameters& m, std::uint64_t seed,
                      ProbeKind kind, Journal& journal) {
  if (kind == ProbeKind::kVerify) throw std::logic_error("run_probe: verification is not a probe");
  const std::string key = probe_key(s, m, seed, kind);
  ProbeResult out;
  if (const auto v = journal.find(key); v && v->size() == 6) {
    out.response = {(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
    out.seconds = (*v)[4];
    out.steps = (*v)[5];
    out.from_journal = true;
    return out;
  }
  const LabResult ucs = run_ucs(lab_config_for(s, m, seed, LabTest::kUcs, kind));
  out.seconds = ucs.wall_seconds + ucs.setup_seconds;
  out.steps = static_cast<double>(ucs.steps);
  out.dem_runs = 1;
  double sigma_t = 0.0;
  if (kind == ProbeKind::kStrength) {
    const LabResult disc = run_brazilian(lab_config_for(s, m, seed, LabTest::kBrazilian, kind));
    sigma_t = disc.sigma_t;
    out.seconds += disc.wall_seconds + disc.setup_seconds;
    out.steps += static_cast<double>(disc.steps);
    out.dem_runs = 2;
  }
  const double sigma_c = kind == ProbeKind::kStrength ? ucs.sigma_c : 0.0;
  out.response = to_dimensionless(ucs.E, ucs.nu, sigma_c, sigma_t, m.k_n, m.R_n, s.radius);
  journal.record(key, {out.response.modulus, out.response.poisson, out.response.compressive,
                       out.response.tensile, out.seconds, out.steps});
  return out;
}

}  // namespace rockdem::calibrate

namespace rockdem::calibrate {

VerificationResult run_verification(const CalibrationSetup& s, const MicroParameters& m,
                                    std::uint64_t seed, Journal& journal,
                                    const std::string& output_stem) {
  const std::string key = "verify" + probe_key(s, m, seed, ProbeKind::kStrength).substr(8);
  VerificationResult out;
  if (const auto v = journal.find(key); v && v->size() == 5) {
    out = {(*v)[0], (*v)[1], (*v)[2], (*v)[3], (*v)[4], true};
    return out;
  }
  LabConfig ucs_config = lab_config_for(s, m, seed, LabTest::kUcs, ProbeKind::kVerify);
  LabConfig disc_config = lab_config_for(s, m, seed, LabTest::kBrazilian, ProbeKind::kVerify);
  const LabResult ucs = run_ucs(ucs_config);
  const LabResult disc = run_brazilian(disc_config);
  if (!output_stem.empty()) {
    ucs_config.output.plot = disc_config.output.plot = true;
    write_lab_result(output_stem + "_ucs.yaml", ucs_config, ucs, {"<calibration>", 1, "", {}});
    write_lab_result(output_stem + "_brazilian.yaml", disc_config, disc,
                     {"<calibration>", 1, "", {}});
  }
  out = {ucs.E,
         ucs.nu,
         ucs.sigma_c,
         disc.sigma_t,
         ucs.wall_seconds + ucs.setup_seconds + disc.wall_seconds + disc.setup_seconds,
         false};
  journal.record(key, {out.E, out.nu, out.sigma_c, out.sigma_t, out.seconds});
  return out;
}

}  // namespace rockdem::calibrate
