// What each scene skips must not change its results: the neighbour rebuild skipped while
// nothing has moved half the skin, the simulation stopped once past the peak, and elastic-only
// probes in place of full tests for E and nu. (Timings with and without each skip are in
// docs/performance.md; no timing is asserted here.)
#include <gtest/gtest.h>

#include "calibrate/lab_scene.hpp"
#include "calibrate/lab_ucs.hpp"
#include "calibrate/probe.hpp"
#include "test_helpers.hpp"

using namespace rockdem;

namespace {

calibrate::LabConfig small_ucs(double stop_fraction = 0.7) {
  return ts::lab_config(
      "material: {k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 86 N, friction: 0.5, "
      "density: 2500 kg/m^3}\n"
      "specimen: {shape: cylinder, diameter: 8 mm, height: 16 mm, radius: 0.5 mm, seed: 3}\n"
      "loading: {strain_rate: 10, stop_fraction: " +
          std::to_string(stop_fraction) + "}\noutput: {snapshot: false, plot: false}\n",
      calibrate::LabTest::kUcs);
}

std::vector<kernel::Vec3> load_elastically(bool always_rebuild, int* rebuilds) {
  auto c = small_ucs();
  c.kernel.always_rebuild = always_rebuild;
  calibrate::LabResult result;
  auto scene = calibrate::make_lab_scene(c, 2, &result);
  auto& sim = *scene.simulation;
  for (int w : {scene.lower, scene.upper}) sim.wall(w).velocity = 0.08 * sim.wall(w).normal;
  sim.run(3000);  // ~0.4 % strain, about half the peak strain: bonds stretch, none breaks
  *rebuilds = sim.rebuilds();
  return sim.particles().position;
}

}  // namespace

TEST(Skips, SkippingNeighbourRebuildsChangesNothing) {
  int lazy = 0, eager = 0;
  const auto skipped = load_elastically(false, &lazy);
  const auto every_step = load_elastically(true, &eager);
  EXPECT_LT(lazy, 10);
  EXPECT_GT(eager, 2999);
  ASSERT_EQ(skipped.size(), every_step.size());
  for (std::size_t a = 0; a < skipped.size(); ++a) ASSERT_EQ(skipped[a], every_step[a]) << a;
}

TEST(Skips, StoppingAfterThePeakKeepsThePeak) {
  const auto early = calibrate::run_ucs(small_ucs(0.7));
  const auto late = calibrate::run_ucs(small_ucs(0.3));
  EXPECT_LT(early.steps, late.steps);
  EXPECT_EQ(early.sigma_c, late.sigma_c);
  EXPECT_EQ(early.E, late.E);
  EXPECT_EQ(early.nu, late.nu);
}

// At 12 particles across, at the default rates (elastic probe 4e-3, full test 8e-3): 0.04 % on
// E r/k_n, 0.001 on nu, a tenth of the steps. (At 8 across the probe and the full test
// disagree by 19 % on E: too few particles for either. With the elastic probe at 8e-3 too,
// 1.9 % and 0.007: it runs at the approach speed throughout.)
TEST(Skips, ElasticOnlyProbeGivesTheFullTestsModulus) {
  calibrate::CalibrationSetup s;
  s.radius = 1e-3;
  s.resolution = 12;
  s.density = 2500;
  s.elastic_strain = 1.4e-3;  // 40 % of sigma_c / E, as the driver sets it
  const calibrate::MicroParameters m{5e7, 0.3 * 5e7, 100.0, 100.0, 0.5};
  const auto dir = ts::scratch("skips-probe");
  calibrate::Journal journal((dir / "journal").string());
  const auto elastic = calibrate::run_probe(s, m, 5, calibrate::ProbeKind::kElastic, journal);
  const auto full = calibrate::run_probe(s, m, 5, calibrate::ProbeKind::kStrength, journal);
  EXPECT_NEAR(elastic.response.modulus / full.response.modulus, 1.0, 0.01);
  EXPECT_NEAR(elastic.response.poisson, full.response.poisson, 0.005);
  EXPECT_LT(elastic.steps, 0.5 * full.steps);
}

// The bond groups in one AVX register or two SSE2 registers: the same bits through the peak,
// with bonds breaking and groups falling back to fewer lanes (kernel/bond_lanes_avx.hpp).
TEST(Kernel, AvxAndSse2BondGroupsGiveTheSameBits) {
  if (!kernel::avx_bond_lanes_available()) GTEST_SKIP() << "no AVX on this CPU or in this build";
  auto run = [](bool avx) {
    auto c = small_ucs(0.7);
    c.kernel.avx_bonds = avx;
    return calibrate::run_ucs(c);
  };
  const auto avx = run(true), sse2 = run(false);
  ASSERT_FALSE(avx.curve.empty());
  EXPECT_GT(avx.curve.back().tensile_breaks, 0);
  EXPECT_EQ(avx.steps, sse2.steps);
  EXPECT_EQ(avx.curve.back().tensile_breaks, sse2.curve.back().tensile_breaks);
  EXPECT_EQ(avx.curve.back().shear_breaks, sse2.curve.back().shear_breaks);
  EXPECT_EQ(avx.energy.kinetic, sse2.energy.kinetic);
  EXPECT_EQ(avx.sigma_c, sse2.sigma_c);
  EXPECT_EQ(avx.E, sse2.E);
  EXPECT_EQ(avx.nu, sse2.nu);
}

TEST(Kernel, ContactLanesAndOneAtATimeGiveTheSameBits) {
  // A slit rock with rolling resistance, where most pairs are contacts, through its peak: the
  // contacts in SIMD lanes (AVX groups of eight where the CPU has AVX) and one at a time.
  auto run = [](bool lanes) {
    auto c = ts::lab_config(
        "material: {k_n: 5.4e6 N/m, k_T: 3.2e6 N/m, R_n: 86 N, R_T: 190 N, friction: 1, "
        "rolling_friction: 1, density: 2500 kg/m^3}\n"
        "specimen: {shape: cylinder, diameter: 8 mm, height: 16 mm, radius: 0.5 mm, seed: 3, "
        "bond_gap: 0.8, slit_fraction: 0.7}\n"
        "loading: {strain_rate: 40, stop_fraction: 0.9}\noutput: {snapshot: false, plot: false}\n",
        calibrate::LabTest::kUcs);
    c.kernel.contact_lanes = lanes;
    return calibrate::run_ucs(c);
  };
  const auto lanes = run(true), one_at_a_time = run(false);
  ASSERT_FALSE(lanes.curve.empty());
  EXPECT_GT(lanes.slit_bonds, lanes.bonds / 2);
  EXPECT_GT(lanes.breaks.size(), 50u) << "steps " << lanes.steps << ", stop " << lanes.stop_reason;
  EXPECT_EQ(lanes.steps, one_at_a_time.steps);
  EXPECT_EQ(lanes.curve.back().tensile_breaks, one_at_a_time.curve.back().tensile_breaks);
  EXPECT_EQ(lanes.curve.back().shear_breaks, one_at_a_time.curve.back().shear_breaks);
  EXPECT_EQ(lanes.energy.kinetic, one_at_a_time.energy.kinetic);
  EXPECT_EQ(lanes.energy.friction, one_at_a_time.energy.friction);
  EXPECT_EQ(lanes.sigma_c, one_at_a_time.sigma_c);
  EXPECT_EQ(lanes.E, one_at_a_time.E);
  EXPECT_EQ(lanes.nu, one_at_a_time.nu);
}
