// Energy balance: the work of the moving walls ends up as kinetic, elastic, damped, frictional
// and broken-bond energy. Central differences conserve energy to O(dt^2), so the balance
// closes to a small fraction, never exactly; a term left out would show as a large error.
#include <gtest/gtest.h>

#include <cmath>

#include "calibrate/lab_ucs.hpp"
#include "kernel/simulation.hpp"
#include "test_helpers.hpp"

using namespace rockdem;
using kernel::Vec3;

namespace {

constexpr double kR = 1e-3, kDensity = 2500.0;

kernel::SimulationOptions options(double local_damping) {
  kernel::SimulationOptions o;
  o.bond = {1e6, 4e5, 50.0, 40.0, 0.0};
  o.local_damping = local_damping;
  return o;
}

}  // namespace

// A held sphere pressed between two walls, the upper one dragged sideways: once the contact
// slides, the drag's work is the Coulomb dissipation plus the shear spring's energy.
TEST(EnergyBalance, WallSlidingOverAHeldSphereIsFrictionWork) {
  constexpr double overlap = 2e-5;
  kernel::Particles p;
  p.add(Vec3(0, 0, kR - overlap), kR, kDensity);
  p.fixed[0] = 1;
  kernel::Simulation s(std::move(p), options(0.0));
  for (int side = 0; side < 2; ++side) {
    kernel::Wall w;
    w.normal = Vec3(0, 0, side == 0 ? 1.0 : -1.0);
    w.point = side == 0 ? Vec3::Zero() : Vec3(0, 0, 2 * kR - 2 * overlap);
    w.stiffness = 1e6;
    w.shear_stiffness = 4e5;
    w.friction = 0.6;
    w.velocity = side == 0 ? Vec3::Zero() : Vec3(0.05, 0, 0);
    s.add_wall(w);
  }
  s.run(20000);
  const auto e = s.energy();
  const double slid = 0.05 * s.time() - 0.6 * 20.0 / 4e5;  // drag distance less the spring's
  EXPECT_NEAR(e.friction, 0.6 * 20.0 * slid, 1e-3 * e.friction);
  EXPECT_LT(std::abs(e.balance_error()), 1e-4);
}

// A stretched bond released between two free spheres rings down under local damping: what
// it stored ends as damping work (and what is left in motion and stretch).
TEST(EnergyBalance, LocalDampingWorkIsWhatTheBondLoses) {
  kernel::Particles p;
  p.add(Vec3::Zero(), kR, kDensity);
  p.add(Vec3(2 * kR, 0, 0), kR, kDensity);
  auto o = options(0.7);
  o.fixed_time_step = 3e-7;  // a tenth of dt_cr: the bookkeeping is tested, not the integrator
  kernel::Simulation s(std::move(p), o);
  s.add_bond(0, 1);
  s.particles().position[1].x() += 1e-5;         // 10 N of tension, below R_n
  s.particles().velocity[0] = Vec3(0, 1e-3, 0);  // and a shearing motion
  s.run(50000);
  const auto e = s.energy();
  EXPECT_GT(e.damping, 0.9 * e.initial);
  EXPECT_LT(std::abs(e.balance_error()), 2e-3)
      << "damping " << e.damping << " initial " << e.initial << " bonds " << e.bond_elastic
      << " kinetic " << e.kinetic;
}

namespace {

// Runs a small UCS past its peak and checks that the whole budget closes within 1 %.
calibrate::LabResult expect_ucs_budget_closes(
    const std::string& material, const std::string& specimen_extra,
    const std::string& size = "diameter: 8 mm, height: 16 mm") {
  const auto c = ts::lab_config("material: {" + material +
                                    ", density: 2500 kg/m^3}\n"
                                    "specimen: {shape: cylinder, " +
                                    size +
                                    ", "
                                    "radius: 0.5 mm, seed: 3" +
                                    specimen_extra +
                                    "}\n"
                                    "loading: {strain_rate: 10}\n"
                                    "output: {snapshot: false, plot: false}\n",
                                calibrate::LabTest::kUcs);
  const auto r = calibrate::run_ucs(c);
  const auto& e = r.energy;
  EXPECT_EQ(r.stop_reason, "post_peak");
  EXPECT_GT(e.friction, 0.0);
  EXPECT_LT(std::abs(e.balance_error()), 0.01)
      << "work " << e.boundary_work << " kinetic " << e.kinetic << " bonds " << e.bond_elastic
      << " contacts " << e.contact_elastic << " damping " << e.damping << " friction " << e.friction
      << " broken " << e.broken;
  return r;
}

}  // namespace

TEST(EnergyBalance, UcsToPostPeakClosesWithinOnePercent) {
  const auto r = expect_ucs_budget_closes(
      "k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 86 N, friction: 0.5", "");
  EXPECT_GT(r.energy.broken, 0.0);
  EXPECT_GT(r.energy.damping, 0.0);
}

// Slit interfaces bear compression from their installed length and carry rolling
// resistance: its plastic work and its springs must be in the budget too.
TEST(EnergyBalance, UcsWithSlitInterfacesAndRollingResistanceClosesWithinOnePercent) {
  const auto r = expect_ucs_budget_closes(
      "k_n: 5.4e6 N/m, k_T: 5.4e6 N/m, R_n: 86 N, R_T: 172 N, friction: 1, rolling_friction: 1",
      ", bond_gap: 0.8, slit_fraction: 0.7");
  EXPECT_GT(r.slit_bonds, r.bonds / 2);
}

// Flat joints: element breaks release energy, broken elements slide, and the interfaces'
// bending springs hold energy too (docs/formulation.md, "Flat joints").
TEST(EnergyBalance, FlatJointedUcsToPostPeakClosesWithinOnePercent) {
  const auto r = expect_ucs_budget_closes(
      "k_n: 5.4e6 N/m, k_T: 2.16e6 N/m, R_n: 86 N, R_T: 172 N, friction: 0.5, "
      "bond_shear_friction: 0.5, flat_joint_elements: 4",
      "", "diameter: 5 mm, height: 10 mm");
  EXPECT_GT(r.energy.broken, 0.0);
}

// A wall that would travel more than half the Verlet skin in one step would skip contacts:
// the run stops with a message instead.
TEST(Instability, TooFastWallStopsTheRunWithAMessage) {
  kernel::Particles p;
  p.add(Vec3(0, 0, kR), kR, kDensity);
  kernel::Simulation s(std::move(p), options(0.0));
  kernel::Wall w;
  w.normal = Vec3::UnitZ();
  w.stiffness = 1e6;
  w.velocity = Vec3(0, 0, 1e3);  // ~3 mm per step against a 0.3 mm skin
  s.add_wall(w);
  try {
    s.run(10);
    FAIL() << "a wall outrunning the skin must stop the run";
  } catch (const kernel::InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("more than half the Verlet skin"), std::string::npos)
        << e.what();
  }
}
