// TARGET.yaml: the laboratory properties a calibration aims at.
#include <gtest/gtest.h>

#include "calibrate/calibration.hpp"
#include "calibrate/hoek_brown.hpp"
#include "calibrate/target.hpp"
#include "io/errors.hpp"

using namespace rockdem;

namespace {
calibrate::CalibrationTarget read(const std::string& yaml) {
  return calibrate::read_target(io::ConfigNode(YAML::Load(yaml), "t.yaml", ""));
}
std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}
const std::string kGood =
    "rock: sandstone\ntarget: {E: 18690 MPa, nu: 0.23, sigma_c: 127 MPa, sigma_t: 12 MPa}\n"
    "density: 2500 kg/m^3\n";
}  // namespace

TEST(Target, ReadsTheShippedSandstone) {
  const auto t = calibrate::read_target(
      io::ConfigNode::load_file(std::string(ROCKDEM_SOURCE_DIR) + "/data/targets/sandstone.yaml"));
  EXPECT_DOUBLE_EQ(t.E, 18.69e9);
  EXPECT_DOUBLE_EQ(t.nu, 0.23);
  EXPECT_DOUBLE_EQ(t.sigma_c, 127e6);
  EXPECT_DOUBLE_EQ(t.sigma_t, 12e6);
  EXPECT_DOUBLE_EQ(t.tolerance.E, 0.02);
  EXPECT_EQ(t.seeds.size(), 3u);
}

TEST(Target, OptionalKeys) {
  const auto t = read(kGood + "radius: 0.5 mm\ntolerance: {E: 1 %, nu: 0.005}\nseeds: [4, 5]\n");
  EXPECT_DOUBLE_EQ(t.radius, 0.5e-3);
  EXPECT_DOUBLE_EQ(t.tolerance.E, 0.01);
  EXPECT_DOUBLE_EQ(t.tolerance.nu, 0.005);
  EXPECT_EQ(t.seeds, (std::vector<std::uint64_t>{4, 5}));
  EXPECT_EQ(t.strength_ratio, 0.0);
  EXPECT_DOUBLE_EQ(read(kGood + "strength_ratio: 2.5\n").strength_ratio, 2.5);
  // The model options default to the seed paper's model.
  EXPECT_DOUBLE_EQ(t.bond_gap, 0.1);
  EXPECT_EQ(t.slit_fraction, 0.0);
  EXPECT_EQ(t.rolling_friction, 0.0);
  const auto slit = read(kGood + "bond_gap: 0.8\nslit_fraction: 0.7\nrolling_friction: 1\n");
  EXPECT_DOUBLE_EQ(slit.bond_gap, 0.8);
  EXPECT_DOUBLE_EQ(slit.slit_fraction, 0.7);
  EXPECT_DOUBLE_EQ(slit.rolling_friction, 1.0);
  EXPECT_EQ(t.discs_per_packing, 1);
  EXPECT_EQ(read(kGood + "discs_per_packing: 4\n").discs_per_packing, 4);
  EXPECT_EQ(t.elastic_packings, 16);
  EXPECT_EQ(read(kGood + "elastic_packings: 0\n").elastic_packings, 0);
  EXPECT_EQ(calibrate::options_for(read(kGood + "elastic_packings: 8\n")).setup.elastic_packings,
            8);
  EXPECT_EQ(t.dimensionless_rate, 0.0);
  EXPECT_DOUBLE_EQ(read(kGood + "dimensionless_rate: 0.016\n").dimensionless_rate, 0.016);
  EXPECT_EQ(t.screening_packings, 0);
  EXPECT_EQ(read(kGood + "seeds: [4, 5, 6]\nscreening_packings: 2\n").screening_packings, 2);
  // From eight seeds on, the first four screen unless the file says otherwise.
  EXPECT_EQ(read(kGood + "seeds: [1, 2, 3, 4, 5, 6, 7]\n").screening_packings, 0);
  EXPECT_EQ(read(kGood + "seeds: [1, 2, 3, 4, 5, 6, 7, 8]\n").screening_packings, 4);
  EXPECT_EQ(
      read(kGood + "seeds: [1, 2, 3, 4, 5, 6, 7, 8]\nscreening_packings: 8\n").screening_packings,
      8);
}

TEST(Target, OptionsCarryTheSpecimenModelAndLoadingRate) {
  const auto plain = calibrate::options_for(read(kGood));
  EXPECT_DOUBLE_EQ(plain.setup.resolution, 14.0);
  EXPECT_DOUBLE_EQ(plain.setup.diameter(), 0.05);
  EXPECT_DOUBLE_EQ(plain.setup.dimensionless_rate,
                   calibrate::CalibrationSetup{}.dimensionless_rate);
  const auto o = calibrate::options_for(
      read(kGood + "resolution: 10\nbond_gap: 0.8\nslit_fraction: 0.7\nrolling_friction: 1\n"
                   "discs_per_packing: 6\ndimensionless_rate: 0.016\nseeds: [4, 5]\n"
                   "verification_seeds: [1001]\n"));
  EXPECT_DOUBLE_EQ(o.setup.diameter(), 0.05);
  EXPECT_DOUBLE_EQ(o.setup.radius, 0.05 / 20.0);
  EXPECT_DOUBLE_EQ(o.setup.bond_gap, 0.8);
  EXPECT_DOUBLE_EQ(o.setup.slit_fraction, 0.7);
  EXPECT_DOUBLE_EQ(o.setup.rolling_friction, 1.0);
  EXPECT_EQ(o.setup.discs_per_packing, 6);
  EXPECT_DOUBLE_EQ(o.setup.dimensionless_rate, 0.016);
  // The elastic probes keep their own rate: they never break a bond.
  EXPECT_DOUBLE_EQ(o.setup.elastic_rate, plain.setup.elastic_rate);
  EXPECT_EQ(o.fit_seeds, (std::vector<std::uint64_t>{4, 5}));
  EXPECT_EQ(o.verify_seeds, (std::vector<std::uint64_t>{1001}));
}

TEST(Target, BadTargetsNameTheKey) {
  EXPECT_NE(error_of("target: {E: 1 GPa, nu: 0.5, sigma_c: 1 MPa, sigma_t: 0.1 MPa}\ndensity: 1\n")
                .find("'target.nu'"),
            std::string::npos);
  EXPECT_NE(error_of("target: {E: 1 GPa, nu: 0.2, sigma_c: 1 MPa}\ndensity: 1\n")
                .find("'target.sigma_t'"),
            std::string::npos);
  EXPECT_NE(error_of("target: {E: -1 GPa, nu: 0.2, sigma_c: 1 MPa, sigma_t: 0.1 MPa}\ndensity: 1\n")
                .find("'target.E'"),
            std::string::npos);
  EXPECT_NE(error_of("target: {E: 1 mm, nu: 0.2, sigma_c: 1 MPa, sigma_t: 0.1 MPa}\ndensity: 1\n")
                .find("expected a pressure"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "resolution: 2\n").find("resolution"), std::string::npos);
  EXPECT_NE(error_of(kGood + "seeds: [1, x]\n").find("'seeds'"), std::string::npos);
  EXPECT_NE(error_of(kGood + "strength_ratio: 9\n").find("'strength_ratio'"), std::string::npos);
  EXPECT_NE(error_of(kGood + "slit_fraction: 1\n").find("'slit_fraction'"), std::string::npos);
  EXPECT_NE(error_of(kGood + "bond_gap: 1.5\n").find("'bond_gap'"), std::string::npos);
  EXPECT_NE(error_of(kGood + "rolling_friction: -1\n").find("'rolling_friction'"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "dimensionless_rate: 0.1\n").find("'dimensionless_rate'"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "dimensionless_rate: 0\n").find("'dimensionless_rate'"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "discs_per_packing: 0\n").find("'discs_per_packing'"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "discs_per_packing: 2.5\n").find("'discs_per_packing'"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "seeds: [1, 2]\nverification_seeds: [1001, 2]\n")
                .find("'verification_seeds' (line 5): disc 0 of seed 2 is packing 2"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "discs_per_packing: 2\nseeds: [1000000005]\nverification_seeds: [5]\n")
                .find("'verification_seeds' (line 6): disc 1 of seed 5 is packing 1000000005"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "discs_per_packing: 64\nseeds: [1099511627000]\n")
                .find("'seeds' (line 5): seed 1099511627000 with discs_per_packing 64"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "seeds: [4, 5]\nscreening_packings: 3\n").find("'screening_packings'"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "screening_packings: 0\n").find("'screening_packings'"),
            std::string::npos);
  EXPECT_NE(error_of(kGood + "tolerence: {E: 1 %}\n").find("did you mean 'tolerance'"),
            std::string::npos);
  EXPECT_NE(error_of("target: {E: 1 GPa, nu: 0.2, sigma_c: 1 MPa, sigma_t: 2 MPa}\ndensity: 1\n")
                .find("must be below"),
            std::string::npos);
}

// The fifth property: sigma_1 at one sigma_3, given directly or as Hoek-Brown's m.
TEST(Target, TriaxialTargetGivenAsSigma1OrHoekBrownM) {
  EXPECT_FALSE(read(kGood).triaxial.active());
  const auto direct = read(kGood + "triaxial: {sigma_3: 5 MPa, sigma_1: 169 MPa}\n");
  EXPECT_DOUBLE_EQ(direct.triaxial.sigma_3, 5e6);
  EXPECT_DOUBLE_EQ(direct.triaxial.sigma_1, 169e6);
  EXPECT_EQ(direct.triaxial.hoek_brown_m, 0.0);
  EXPECT_DOUBLE_EQ(direct.tolerance.sigma_1, 0.05);
  // Hoek-Brown by hand: 5 + 127 sqrt(17 x 5 / 127 + 1) = 169.0853... MPa.
  const auto m = read(kGood +
                      "triaxial: {sigma_3: 5 MPa, hoek_brown_m: 17}\n"
                      "tolerance: {sigma_1: 8 %}\n");
  EXPECT_NEAR(m.triaxial.sigma_1, 169.0853e6, 0.0001e6);
  EXPECT_DOUBLE_EQ(m.triaxial.hoek_brown_m, 17.0);
  EXPECT_DOUBLE_EQ(m.tolerance.sigma_1, 0.08);
  EXPECT_NEAR(calibrate::hoek_brown_m(127e6, 5e6, m.triaxial.sigma_1), 17.0, 1e-9);
  // m = 0 is Tresca's limit: the deviator at failure is sigma_c whatever sigma_3.
  EXPECT_DOUBLE_EQ(calibrate::hoek_brown_sigma_1(127e6, 5e6, 0.0), 132e6);
}

TEST(Target, BadTriaxialTargetsNameTheKey) {
  auto error = [](const std::string& extra) { return error_of(kGood + extra); };
  EXPECT_NE(error("triaxial: {sigma_1: 169 MPa}\n").find("'triaxial.sigma_3': is missing"),
            std::string::npos);
  EXPECT_NE(error("triaxial: {sigma_3: 5 MPa}\n").find("give exactly one of sigma_1"),
            std::string::npos);
  EXPECT_NE(error("triaxial: {sigma_3: 5 MPa, sigma_1: 169 MPa, hoek_brown_m: 17}\n")
                .find("give exactly one of sigma_1"),
            std::string::npos);
  EXPECT_NE(error("triaxial: {sigma_3: 0 MPa, sigma_1: 169 MPa}\n").find("'triaxial.sigma_3'"),
            std::string::npos);
  EXPECT_NE(error("triaxial: {sigma_3: 200 MPa, sigma_1: 400 MPa}\n").find("'triaxial.sigma_3'"),
            std::string::npos);
  // Weaker confined than sigma_c + sigma_3: Hoek-Brown m below 0.
  EXPECT_NE(error("triaxial: {sigma_3: 5 MPa, sigma_1: 130 MPa}\n").find("'triaxial.sigma_1'"),
            std::string::npos);
  EXPECT_NE(error("triaxial: {sigma_3: 5 MPa, hoek_brown_m: -1}\n").find("'triaxial.hoek_brown_m'"),
            std::string::npos);
  EXPECT_NE(error("triaxial: {sigma_3: 5 MPa, sigma_1: 1 mm}\n").find("expected a pressure"),
            std::string::npos);
  EXPECT_NE(error("triaxial: {sigma_3: 5 MPa, sigma_2: 1 MPa, sigma_1: 169 MPa}\n")
                .find("'triaxial.sigma_2'"),
            std::string::npos);
  EXPECT_NE(error("tolerance: {sigma_1: 5 %}\n").find("'tolerance.sigma_1'"), std::string::npos);
}
