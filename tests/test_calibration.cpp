// Calibration: the journal, the response curves, and a round trip through the whole driver.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "calibrate/calibration.hpp"
#include "calibrate/journal.hpp"
#include "calibrate/params_file.hpp"
#include "calibrate/probe.hpp"
#include "calibrate/response_model.hpp"
#include "test_helpers.hpp"

using namespace rockdem::calibrate;

TEST(Journal, RecordsSurviveReopeningAndTornLinesAreIgnored) {
  const auto dir = ts::scratch("journal");
  const std::string path = (dir / "j.journal").string();
  {
    Journal j(path);
    j.record("a s=0.1", {1.0, 0.123456789012345678, -3e-9});
    j.record("b s=0.2", {2.0});
  }
  // A kill -9 in the middle of a write leaves a line without its count and terminator.
  std::ofstream(path, std::ios::app) << "c s=0.3\t4 5";
  Journal j(path);
  EXPECT_EQ(j.size(), 2u);
  const auto a = j.find("a s=0.1");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ((*a)[1], 0.123456789012345678);  // bit-exact round trip
  EXPECT_EQ((*a)[2], -3e-9);
  EXPECT_FALSE(j.find("c s=0.3").has_value());
  j.record("c s=0.3", {4.0, 5.0});  // appended after the torn fragment, on its own line
  Journal again(path);
  EXPECT_EQ(again.size(), 3u);
  EXPECT_EQ((*again.find("c s=0.3"))[1], 5.0);
}

TEST(ResponseCurve, RecoversTheCoefficientsOfItsOwnForm) {
  // nu(s) = (c - s)/(a + b s) with a = 3.2, b = 0.8, c = 1.05.
  std::vector<CurvePoint> nu, strength;
  for (double s : {0.05, 0.1, 0.2, 0.4, 0.8}) nu.push_back({s, (1.05 - s) / (3.2 + 0.8 * s), 1.0});
  ResponseCurve poisson(ResponseCurve::Form::kPoisson);
  poisson.fit(nu);
  for (double s : {0.07, 0.3, 0.9}) EXPECT_NEAR(poisson(s), (1.05 - s) / (3.2 + 0.8 * s), 1e-6);
  for (double q : {0.5, 1.0, 2.0, 4.0})
    strength.push_back({q, 0.6 * (1.0 - std::exp(-1.3 * q)), 1.0});
  ResponseCurve curve(ResponseCurve::Form::kStrength);
  curve.fit(strength);
  EXPECT_NEAR(curve.coefficients()[0], 0.6, 1e-6);
  EXPECT_NEAR(curve.coefficients()[1], 1.3, 1e-5);
}

TEST(ResponseCurve, FewPointsMoveOnlyTheScale) {
  ResponseCurve modulus(ResponseCurve::Form::kModulus);
  const double shape_at_half = modulus(0.5) / modulus.coefficients()[0];
  modulus.fit({{0.5, 0.4, 1.0}});
  EXPECT_NEAR(modulus(0.5), 0.4, 1e-9);
  EXPECT_NEAR(modulus(0.5) / modulus.coefficients()[0], shape_at_half, 1e-12);
}

namespace {
// Small specimens of 1 mm spheres, `resolution` across, fitted on packing 7 alone.
CalibrationOptions small_calibration(double resolution, std::uint64_t verify_seed) {
  CalibrationOptions options;
  options.setup.radius = 1e-3;
  options.setup.resolution = resolution;
  options.setup.density = 2500;
  options.fit_seeds = {7};
  options.verify_seeds = {verify_seed};
  return options;
}

// The seed paper's sandstone (data/targets/sandstone.yaml) as a target named `rock`.
CalibrationTarget sandstone_target(const char* rock, double density) {
  CalibrationTarget target;
  target.rock = rock;
  target.E = 18.69e9;
  target.nu = 0.23;
  target.sigma_c = 127e6;
  target.sigma_t = 12e6;
  target.density = density;
  return target;
}

// The target of a round trip: the macro properties that `picked` gives on `seeds`.
CalibrationTarget target_of(const char* rock, const CalibrationSetup& s,
                            const MicroParameters& picked, const std::vector<std::uint64_t>& seeds,
                            Journal& journal) {
  const Achieved truth = verify(s, picked, seeds, journal, nullptr, nullptr, {});
  CalibrationTarget target;
  target.rock = rock;
  target.E = truth.E.mean;
  target.nu = truth.nu.mean;
  target.sigma_c = truth.sigma_c.mean;
  target.sigma_t = truth.sigma_t.mean;
  target.density = s.density;
  target.friction = picked.friction;
  return target;
}

void expect_calibrated_within_tolerance(const CalibrationOutcome& out,
                                        const CalibrationTarget& target) {
  EXPECT_EQ(out.status, CalibrationStatus::kCalibrated);
  EXPECT_NEAR(out.error_E, 0.0, target.tolerance.E);
  EXPECT_NEAR(out.error_nu, 0.0, target.tolerance.nu);
  EXPECT_NEAR(out.error_sigma_c, 0.0, target.tolerance.sigma_c);
  EXPECT_NEAR(out.error_sigma_t, 0.0, target.tolerance.sigma_t);
}
}  // namespace

// Round trip: pick micro-parameters, simulate their macro properties, calibrate from those,
// and recover them. Small specimens (10 particles across) and one packing at a dimensionless
// rate of 4e-3 (the default until stop 13), so it runs in about a minute and a half; fitting
// and checking on the same packing tests the search itself, free of packing-to-packing
// scatter. (At 1e-2, a single small specimen's sigma_c jumped by 4 % between nearby
// parameters: small specimens are more rate-sensitive than the full-size ones the default
// was chosen on.)
TEST(Calibration, RoundTripRecoversPickedMicroParametersAndChecksAConfinedStrength) {
  CalibrationOptions options = small_calibration(10, 7);
  CalibrationSetup& s = options.setup;
  s.dimensionless_rate = 4e-3;
  const MicroParameters picked{5e7, 0.3 * 5e7, 100.0, 1.0 * 100.0, 0.5};
  const auto dir = ts::scratch("round-trip");
  Journal journal((dir / "params.yaml.journal").string());
  const CalibrationTarget target = target_of("round-trip", s, picked, {7}, journal);
  const CalibrationOutcome out = calibrate(target, options, journal);
  expect_calibrated_within_tolerance(out, target);
  EXPECT_NEAR(out.point.stiffness_ratio, 0.3, 0.05);
  EXPECT_NEAR(out.micro.k_n / picked.k_n, 1.0, 0.1);
  EXPECT_LE(out.strength_runs, 20);
  EXPECT_GT(out.simulated_tests, 0);
  EXPECT_EQ(out.simulated_tests, out.laboratory_tests);

  // Interrupted and started again with the same journal: nothing is simulated twice and the
  // result is the same to the last bit.
  Journal reopened((dir / "params.yaml.journal").string());
  const CalibrationOutcome again = calibrate(target, options, reopened);
  EXPECT_EQ(again.simulated_tests, 0);
  EXPECT_EQ(again.laboratory_tests, out.laboratory_tests);
  EXPECT_EQ(again.micro.k_n, out.micro.k_n);
  EXPECT_EQ(again.micro.R_n, out.micro.R_n);
  EXPECT_EQ(again.micro.R_T, out.micro.R_T);
  EXPECT_EQ(again.verified.sigma_t.mean, out.verified.sigma_t.mean);

  // A fifth property, sigma_1 at sigma_3 = 10 % of sigma_c, verified on a confined prism of
  // the verification packing. From the same journal only that prism is simulated. The
  // picked parameters' own sigma_1 is met; one 30 % above it is unreachable, since friction
  // and rolling resistance are not searched, and the four-property point is kept.
  CalibrationOptions confined = options;
  confined.setup.confining_stress = 0.1 * target.sigma_c;
  const Achieved picked_confined =
      verify(confined.setup, picked, {7}, reopened, nullptr, nullptr, {});
  ASSERT_EQ(picked_confined.sigma_1.n, 1);
  EXPECT_GT(picked_confined.sigma_1.mean, target.sigma_c + confined.setup.confining_stress);
  CalibrationTarget five = target;
  five.triaxial = {confined.setup.confining_stress, picked_confined.sigma_1.mean, 0.0};
  // The four targets leave the fit a few per cent from the picked k_n and k_T/k_n, and its
  // sigma_1 came out 5.1 % above the picked parameters' (74.9 against 71.3 MPa).
  five.tolerance.sigma_1 = 0.1;
  const CalibrationOutcome met = calibrate(five, confined, reopened);
  EXPECT_EQ(met.status, CalibrationStatus::kCalibrated);
  EXPECT_EQ(met.simulated_tests, 1);
  EXPECT_EQ(met.laboratory_tests, out.laboratory_tests + 1);
  ASSERT_EQ(met.verified.sigma_1.n, 1);
  EXPECT_NEAR(met.error_sigma_1, 0.0, five.tolerance.sigma_1);
  EXPECT_EQ(met.micro.R_n, out.micro.R_n);
  five.triaxial.sigma_1 *= 1.3;
  const CalibrationOutcome missed = calibrate(five, confined, reopened);
  EXPECT_EQ(missed.status, CalibrationStatus::kUnreachable);
  EXPECT_EQ(missed.simulated_tests, 0);
  EXPECT_NEAR(missed.error_sigma_1, met.verified.sigma_1.mean / five.triaxial.sigma_1 - 1.0, 1e-12);
  ASSERT_FALSE(missed.unmet.empty());
  EXPECT_NE(missed.unmet.back().find("sigma_1 at sigma_3"), std::string::npos);
  EXPECT_NE(missed.suggestion.find("raise friction or rolling_friction"), std::string::npos);
  EXPECT_EQ(missed.micro.R_n, out.micro.R_n);
}

// Screening: the elastic search and the two initial strength probes run on the first of two
// fitting packings, the strength rounds on both. The pick is recovered as without screening,
// the probes ran where they should, and the screening packing's draw was measured in pairs
// (packing 7 alone differs from the mean of 7 and 9) and applied. Same small specimens and
// rate as the round trip; truth and verification on the fitting packings, as there.
TEST(Calibration, ScreeningOnOnePackingRecoversPickedMicroParameters) {
  CalibrationOptions options = small_calibration(10, 7);
  options.fit_seeds = {7, 9};
  options.verify_seeds = {7, 9};
  options.screening_packings = 1;
  CalibrationSetup& s = options.setup;
  s.dimensionless_rate = 4e-3;
  const MicroParameters picked{5e7, 0.3 * 5e7, 100.0, 1.0 * 100.0, 0.5};
  const auto dir = ts::scratch("screening");
  Journal journal((dir / "params.yaml.journal").string());
  CalibrationTarget target = target_of("screening", s, picked, {7, 9}, journal);
  target.strength_ratio = 1.0;
  const CalibrationOutcome out = calibrate(target, options, journal);
  expect_calibrated_within_tolerance(out, target);
  EXPECT_NEAR(out.point.stiffness_ratio, 0.3, 0.05);
  EXPECT_NEAR(out.micro.k_n / picked.k_n, 1.0, 0.1);
  EXPECT_NEAR(out.micro.R_n / picked.R_n, 1.0, 0.1);
  int elastic = 0, screened_strength = 0, full_strength = 0;
  for (const auto& p : out.probes) {
    if (p.kind == ProbeKind::kElastic) {
      EXPECT_EQ(p.packings, 1);
      ++elastic;
    } else if (p.round == 0) {
      EXPECT_EQ(p.packings, 1);
      ++screened_strength;
    } else {
      EXPECT_EQ(p.packings, 2);
      ++full_strength;
    }
  }
  EXPECT_EQ(out.elastic_runs, elastic);
  EXPECT_EQ(screened_strength, 2);
  EXPECT_GE(full_strength, 1);
  EXPECT_EQ(out.strength_runs, screened_strength + 2 * full_strength);
  EXPECT_EQ(out.fitted.sigma_c.n, 2);  // the result's own probe ran on both packings
  EXPECT_NE(out.screening_factor_c, 1.0);
  EXPECT_NEAR(out.screening_factor_c, 1.0, 0.2);
  EXPECT_NE(out.screening_factor_t, 1.0);
  EXPECT_NEAR(out.screening_factor_t, 1.0, 0.2);
}

// An unreachable target (the sandstone's sigma_c/sigma_t = 10.6; the plain model gives ~5):
// the closest point, the unmet strength ratio and the range of R_T/R_n the targets leave
// open; then the same target with R_T/R_n fixed by the target file, which every strength
// proposal and the result must keep. Small specimens (8 across) on one packing at the default
// rate, one elastic round; the second calibration reuses the first one's elastic and initial
// strength probes.
TEST(Calibration, UnreachableTargetReportsTheOpenStrengthRatioAndAFixedOneIsKept) {
  CalibrationOptions options = small_calibration(8, 8);
  const CalibrationSetup& s = options.setup;
  options.max_elastic_rounds = 1;  // nu need not be met closely here
  CalibrationTarget target = sandstone_target("unreachable", s.density);
  const auto dir = ts::scratch("unreachable");
  Journal journal((dir / "params.yaml.journal").string());
  const CalibrationOutcome searched = calibrate(target, options, journal);
  EXPECT_EQ(searched.status, CalibrationStatus::kUnreachable);
  bool ratio_named = false;
  for (const auto& u : searched.unmet) ratio_named |= u.find("sigma_c/sigma_t") == 0;
  EXPECT_TRUE(ratio_named);
  EXPECT_FALSE(searched.undetermined.empty());
  EXPECT_LE(searched.strength_ratio_family_min, searched.point.strength_ratio * (1 + 1e-9));
  EXPECT_GE(searched.strength_ratio_family_max, searched.point.strength_ratio * (1 - 1e-9));
  EXPECT_GT(searched.strength_ratio_family_max, 1.05 * searched.strength_ratio_family_min);

  target.strength_ratio = 2.0;
  const CalibrationOutcome fixed = calibrate(target, options, journal);
  EXPECT_EQ(fixed.status, CalibrationStatus::kUnreachable);
  EXPECT_DOUBLE_EQ(fixed.point.strength_ratio, 2.0);
  EXPECT_NEAR(fixed.micro.R_T / fixed.micro.R_n, 2.0, 1e-12);
  EXPECT_TRUE(fixed.undetermined.empty());
  for (const auto& p : fixed.probes)
    if (p.kind == ProbeKind::kStrength && p.round > 0) {
      EXPECT_DOUBLE_EQ(p.point.strength_ratio, 2.0);
    }
  EXPECT_NEAR(fixed.point.stiffness_ratio / searched.point.stiffness_ratio, 1.0, 1e-3);
  EXPECT_GT(fixed.simulated_tests, 0);
  EXPECT_LT(fixed.simulated_tests, fixed.laboratory_tests);  // elastic probes came from the journal
}

TEST(Calibration, BadTargetsExitWithCode2AndWriteNothing) {
  const auto dir = ts::scratch("calibrate-bad");
  const struct {
    const char* target;
    const char* fragment;
  } cases[] = {
      {"rock: x\ntarget: {E: 10 GPa, nu: 0.6, sigma_c: 100 MPa, sigma_t: 10 MPa}\n"
       "density: 2500 kg/m^3\n",
       "target.nu"},
      {"rock: x\ntarget: {E: 10 GPa, nu: 0.2, sigma_t: 10 MPa}\ndensity: 2500 kg/m^3\n",
       "target.sigma_c"},
      {"rock: x\ntarget: {E: -10 GPa, nu: 0.2, sigma_c: 100 MPa, sigma_t: 10 MPa}\n"
       "density: 2500 kg/m^3\n",
       "target.E"},
      {"rock: x\ntarget: {E: 10 GPa, nu: 0.2, sigma_c: 100 MPa, sigma_t: 10 MPa}\n"
       "density: 2500 kg/m^3\nresolutoin: 12\n",
       "resolution"},
  };
  for (const auto& c : cases) {
    ts::write_text(dir / "t.yaml", c.target);
    const auto r = ts::run_rockdem("calibrate " + (dir / "t.yaml").string() + " -o " +
                                   (dir / "out" / "p.yaml").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.fragment), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.target;
  }
}

// A PARAMS.yaml with a triaxial target gives `rockdem verify` back the confined test it was
// verified with: sigma_3, the target sigma_1 and its m, the tolerance and the stop fraction.
TEST(ParamsFile, TriaxialTargetSurvivesWriteAndRead) {
  CalibrationTarget target = sandstone_target("five", 2500);
  target.triaxial = {5e6, 169.0853e6, 17.0};
  target.tolerance.sigma_1 = 0.07;
  CalibrationOptions options = small_calibration(10, 1001);
  options.setup.confining_stress = 5e6;
  options.setup.triaxial_stop_fraction = 0.85;
  CalibrationOutcome outcome;
  outcome.status = CalibrationStatus::kUnreachable;
  outcome.micro = {5e7, 1.5e7, 100.0, 200.0, 0.5};
  outcome.verified.sigma_1 = statistic_of({221e6});
  const auto dir = ts::scratch("params-triaxial");
  const std::string path = (dir / "params.yaml").string();
  write_params(path, target, options, outcome, {"t.yaml", "calibrate t.yaml", 1, 1.0});
  const ParamsFile back = read_params(rockdem::io::ConfigNode::load_file(path));
  EXPECT_DOUBLE_EQ(back.setup.confining_stress, 5e6);
  EXPECT_DOUBLE_EQ(back.setup.triaxial_stop_fraction, 0.85);
  EXPECT_DOUBLE_EQ(back.target.triaxial.sigma_3, 5e6);
  EXPECT_DOUBLE_EQ(back.target.triaxial.sigma_1, 169.0853e6);
  EXPECT_DOUBLE_EQ(back.target.triaxial.hoek_brown_m, 17.0);
  EXPECT_DOUBLE_EQ(back.target.tolerance.sigma_1, 0.07);
  const YAML::Node yaml = YAML::LoadFile(path);
  EXPECT_DOUBLE_EQ(yaml["achieved"]["sigma_1"]["values"][0].as<double>(), 221.0);
  EXPECT_NEAR(yaml["errors"]["sigma_1"].as<double>(), 221.0 / 169.0853 - 1.0, 1e-12);
  // A target that gave sigma_1 itself has no m; the file leaves it out and reads back as none
  // (until stop 37 reading it failed: the absent m was checked as a value of 0).
  const std::string given = (dir / "given.yaml").string();
  CalibrationTarget by_sigma_1 = target;
  by_sigma_1.triaxial.hoek_brown_m = 0.0;
  write_params(given, by_sigma_1, options, outcome, {"t.yaml", "calibrate t.yaml", 1, 1.0});
  EXPECT_FALSE(YAML::LoadFile(given)["triaxial"]["hoek_brown_m"]);
  const ParamsFile given_back = read_params(rockdem::io::ConfigNode::load_file(given));
  EXPECT_DOUBLE_EQ(given_back.target.triaxial.sigma_1, 169.0853e6);
  EXPECT_EQ(given_back.target.triaxial.hoek_brown_m, 0.0);
  // Without a triaxial target the file has none of it, and verify runs no prism.
  const std::string plain = (dir / "plain.yaml").string();
  CalibrationTarget four = target;
  four.triaxial = {};
  write_params(plain, four, small_calibration(10, 1001), outcome,
               {"t.yaml", "calibrate t.yaml", 1, 1.0});
  EXPECT_FALSE(YAML::LoadFile(plain)["triaxial"]);
  EXPECT_EQ(read_params(rockdem::io::ConfigNode::load_file(plain)).setup.confining_stress, 0.0);
}

// A new calibration writes the loading control it ran with, and its file reads back with it, as
// a lab config taking its rock from the file does; a file written before loading.control was
// calibrated with the older output_samples control and keeps it (docs/laboratory.md, "Loading
// control").
TEST(ParamsFile, LoadingControlSurvivesWriteAndRead) {
  CalibrationTarget target = sandstone_target("four", 2500);
  CalibrationOutcome outcome;
  outcome.status = CalibrationStatus::kUnreachable;
  outcome.micro = {5e7, 1.5e7, 100.0, 200.0, 0.5};
  const auto dir = ts::scratch("params-control");
  const std::string path = (dir / "params.yaml").string();
  write_params(path, target, small_calibration(10, 1001), outcome,
               {"t.yaml", "calibrate t.yaml", 1, 1.0});
  EXPECT_EQ(YAML::LoadFile(path)["loading"]["control"].as<std::string>(), "ramp");
  EXPECT_EQ(read_params(rockdem::io::ConfigNode::load_file(path)).setup.control,
            rockdem::calibrate::LoadingControl::kRamp);
  EXPECT_EQ(rockdem::calibrate::read_calibrated_rock(path).control,
            rockdem::calibrate::LoadingControl::kRamp);
  // A file without the key was calibrated before the ramp control: it keeps the older one.
  const std::string older_file = (dir / "older.yaml").string();
  {
    YAML::Node written = YAML::LoadFile(path);
    written["loading"].remove("control");
    std::ofstream(older_file) << written;
  }
  EXPECT_EQ(read_params(rockdem::io::ConfigNode::load_file(older_file)).setup.control,
            rockdem::calibrate::LoadingControl::kOutputSamples);
  EXPECT_EQ(rockdem::calibrate::read_calibrated_rock(older_file).control,
            rockdem::calibrate::LoadingControl::kOutputSamples);
  // The probes of the two controls are different runs: their journal keys differ.
  auto ramp = small_calibration(10, 1001).setup;
  auto older = ramp;
  older.control = rockdem::calibrate::LoadingControl::kOutputSamples;
  const rockdem::calibrate::MicroParameters m{5e7, 1.5e7, 100.0, 200.0, 0.5};
  EXPECT_NE(rockdem::calibrate::probe_key(ramp, m, 1, rockdem::calibrate::ProbeKind::kStrength),
            rockdem::calibrate::probe_key(older, m, 1, rockdem::calibrate::ProbeKind::kStrength));
}

// PARAMS.yaml carries the verification-noise block (calibrate/verification_noise.hpp), and a
// file with it still reads back, for `rockdem verify` and for a lab config's `params:`.
TEST(ParamsFile, NoiseBlockIsWrittenAndTheFileStaysReadable) {
  const CalibrationTarget target = sandstone_target("noisy", 2500);
  CalibrationOutcome outcome;
  outcome.status = CalibrationStatus::kUnverified;
  outcome.micro = {5e7, 1.5e7, 100.0, 200.0, 0.5};
  using rockdem::calibrate::statistic_of;
  for (auto* a : {&outcome.fitted, &outcome.verified}) {
    a->E = statistic_of({18.69e9, 18.79e9, 18.59e9});
    a->nu = statistic_of({0.23, 0.231, 0.229});
    a->sigma_c = statistic_of({127e6, 128e6, 126e6});
    a->sigma_t = statistic_of({11e6, 12e6, 13e6});
  }
  const auto dir = ts::scratch("params-noise");
  const std::string path = (dir / "params.yaml").string();
  auto options = small_calibration(10, 1001);
  options.verify_seeds = {1001, 1002, 1003};
  write_params(path, target, options, outcome, {"t.yaml", "calibrate t.yaml", 1, 1.0});
  const YAML::Node noise = YAML::LoadFile(path)["noise"];
  ASSERT_TRUE(noise);
  EXPECT_NEAR(noise["sigma_t"]["scatter"].as<double>(), 1.0 / 12.0, 1e-9);
  EXPECT_EQ(noise["sigma_t"]["packings_needed"].as<int>(), 62);  // 8 (0.0833/0.03)^2 = 61.7
  EXPECT_NEAR(noise["E"]["z"].as<double>(), 0.0, 1e-9);
  EXPECT_NO_THROW(read_params(rockdem::io::ConfigNode::load_file(path)));
  EXPECT_NO_THROW(rockdem::calibrate::read_calibrated_rock(path));
}
