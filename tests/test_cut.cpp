// Cutting scenes: the analytical models, the cut config's validation, chips, the damage zone,
// and the sleeping far field's exactness.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "cutting/analytical.hpp"
#include "cutting/chips.hpp"
#include "cutting/cut_config.hpp"
#include "cutting/cut_scene.hpp"
#include "cutting/damage_zone.hpp"
#include "io/errors.hpp"
#include "kernel/simulation.hpp"
#include "test_helpers.hpp"

using namespace rockdem;
using kernel::Vec3;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const std::string kBase = R"(
rock: {material: {k_n: 1e8 N/m, k_T: 2e7 N/m, R_n: 400 N, R_T: 3000 N, density: 2500 kg/m^3}, calibrated_radius: 2 mm}
block: {length: 80 mm, width: 80 mm, height: 40 mm}
tool: {type: pick}
motion: {type: linear, depth: 8 mm}
)";

std::string cut_error(const std::string& yaml, const std::string& key, const std::string& value) {
  io::ConfigNode root(YAML::Load(yaml), "case.yaml", "");
  if (!key.empty()) root.set(key, value);
  try {
    cutting::read_cut_config(root);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no error";
}

// Options for two-sphere energy checks: the case's bond law, no damping, so that every joule
// the budget books can be traced.
kernel::SimulationOptions undamped_pair_options() {
  kernel::SimulationOptions o;
  o.bond = {1e6, 4e5, 50, 40, 0};
  o.local_damping = 0.0;
  return o;
}

// Two 1 mm spheres of density 2500 kg/m^3, the first at the origin, the second at `second`.
kernel::Particles sphere_pair(const Vec3& second) {
  kernel::Particles p;
  p.add(Vec3(0, 0, 0), 1e-3, 2500);
  p.add(second, 1e-3, 2500);
  return p;
}

}  // namespace

TEST(Analytical, EvansGoktanAndCsmMatchHandComputedValues) {
  // Evans: 16 pi (12 MPa)^2 (10 mm)^2 / (cos^2 40 deg x 127 MPa) = 9.71 kN.
  const double evans = cutting::evans_cutting_force(127e6, 12e6, 0.01, 80 * kDeg);
  EXPECT_NEAR(evans,
              16 * std::numbers::pi * 144e12 * 1e-4 / (std::pow(std::cos(40 * kDeg), 2) * 127e6),
              1e-9 * evans);
  EXPECT_NEAR(evans, 9713.0, 1.0);
  // Both pick models scale with the square of the depth.
  EXPECT_NEAR(cutting::evans_cutting_force(127e6, 12e6, 0.02, 80 * kDeg) / evans, 4.0, 1e-12);
  const double goktan = cutting::goktan_cutting_force(12e6, 0.01, 80 * kDeg, 0.3);
  const double a = 40 * kDeg + std::atan(0.3);
  EXPECT_NEAR(goktan, 4 * std::numbers::pi * 12e6 * 1e-4 * std::pow(std::sin(a), 2) / std::cos(a),
              1e-9 * goktan);
  // CSM, 17-inch disc, 12.7 mm tip, 5 mm penetration, 80 mm spacing.
  const auto f = cutting::csm_disc_forces(150e6, 10e6, 0.2159, 0.0127, 0.005, 0.08);
  EXPECT_NEAR(f.contact_angle, std::acos((0.2159 - 0.005) / 0.2159), 1e-15);
  EXPECT_NEAR(f.normal / f.rolling, 1.0 / std::tan(0.5 * f.contact_angle), 1e-12);
  const double p0 = 2.12 * std::cbrt(0.08 * 150e6 * 150e6 * 10e6 /
                                     (f.contact_angle * std::sqrt(0.2159 * 0.0127)));
  EXPECT_NEAR(f.total, f.contact_angle * 0.2159 * 0.0127 * p0 / 1.2, 1e-9 * f.total);
  EXPECT_GT(f.normal, 100e3);  // a few hundred kN: the usual order for a 17-inch disc
  EXPECT_LT(f.normal, 500e3);
}

TEST(CutConfig, ValidCaseReadsAndRescalesTheMaterialByHuangsScaling) {
  io::ConfigNode root(YAML::Load(kBase), "case.yaml", "");
  root.set("rock.radius", "2.5 mm");
  const auto c = cutting::read_cut_config(root);
  EXPECT_NEAR(c.rock.material.k_n, 1.25e8, 1e-3);   // x 1.25
  EXPECT_NEAR(c.rock.material.R_n, 625.0, 1e-9);    // x 1.25^2
  EXPECT_NEAR(c.motion.attack_angle, 0.87, 1e-12);  // default
  EXPECT_NEAR(c.sleep.distance, 4 * 8e-3, 1e-15);   // 4 depths
  EXPECT_EQ(c.motion.tracks.size(), 1u);
}

TEST(CutConfig, ToolStiffnessIsTheRocksKnTimesTheRatioOrGivenInNewtonsPerMetre) {
  const auto tool_stiffness = [](const std::vector<std::pair<std::string, std::string>>& set) {
    io::ConfigNode root(YAML::Load(kBase), "case.yaml", "");
    root.set("rock.radius", "2.5 mm");  // k_n 1.25e8 N/m here (Huang's scaling)
    for (const auto& [key, value] : set) root.set(key, value);
    return cutting::read_cut_config(root).tool.stiffness;
  };
  EXPECT_NEAR(tool_stiffness({}), 1.25e8, 1e-3);
  EXPECT_NEAR(tool_stiffness({{"tool.stiffness_ratio", "10"}}), 1.25e9, 1e-2);
  EXPECT_DOUBLE_EQ(tool_stiffness({{"tool.stiffness", "2e9 N/m"}}), 2e9);
  io::ConfigNode root(YAML::Load(kBase), "case.yaml", "");
  root.set("tool.stiffness", "2e9 N/m");
  root.set("tool.stiffness_ratio", "10");
  try {
    cutting::read_cut_config(root);
    ADD_FAILURE() << "both tool.stiffness and tool.stiffness_ratio were accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tool.stiffness_ratio"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not both"), std::string::npos) << e.what();
  }
  // A case file's ratio gives way to a stiffness set on the command line, and the reverse.
  YAML::Node file_node = YAML::Load(kBase);
  file_node["tool"]["stiffness_ratio"] = 10;
  io::ConfigNode from_file(file_node, "case.yaml", "");
  from_file.set("rock.radius", "2.5 mm");
  EXPECT_NEAR(cutting::read_cut_config(from_file).tool.stiffness, 1.25e9, 1e-2);
  from_file.set("tool.stiffness", "2e9 N/m");
  EXPECT_DOUBLE_EQ(cutting::read_cut_config(from_file).tool.stiffness, 2e9);
  YAML::Node absolute_node = YAML::Load(kBase);
  absolute_node["tool"]["stiffness"] = "2e9 N/m";
  io::ConfigNode absolute_file(absolute_node, "case.yaml", "");
  absolute_file.set("rock.radius", "2.5 mm");
  absolute_file.set("tool.stiffness_ratio", "3");
  EXPECT_NEAR(cutting::read_cut_config(absolute_file).tool.stiffness, 3.75e8, 1e-3);
  absolute_node["tool"]["stiffness_ratio"] = 3;  // both in the file: refused
  EXPECT_NE(cut_error(YAML::Dump(absolute_node), "", "").find("not both"), std::string::npos);
  for (const char* bad : {"0", "-1", "2000"}) {
    const std::string e = cut_error(kBase, "tool.stiffness_ratio", bad);
    EXPECT_NE(e.find("tool.stiffness_ratio"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("(0, 1000]"), std::string::npos) << bad << ": " << e;
  }
}

TEST(CutConfig, BadInputNamesFileKeyAndRange) {
  EXPECT_NE(cut_error(kBase, "motion.depth", "40 mm").find("below 0.8 x block.height"),
            std::string::npos);
  EXPECT_NE(cut_error(kBase, "motion.speed", "-1 m/s").find("motion.speed"), std::string::npos);
  EXPECT_NE(cut_error(kBase, "motion.type", "rolling").find("rolling needs tool.type: disc"),
            std::string::npos);
  EXPECT_NE(cut_error(kBase, "tool.fricton", "0.3").find("friction"), std::string::npos);
  EXPECT_NE(cut_error(kBase, "tool.cone_angle", "200 deg").find("tool.cone_angle"),
            std::string::npos);
  const std::string limit = cut_error(kBase, "tool.overlap_limit", "0");
  EXPECT_NE(limit.find("tool.overlap_limit"), std::string::npos) << limit;
  EXPECT_NE(limit.find("(0, 1]"), std::string::npos) << limit;
  EXPECT_NE(cut_error(kBase, "tool.depth", "1").find("case.yaml"), std::string::npos);
  EXPECT_NE(cut_error(kBase, "motion.passes", "3").find("motion.spacing"), std::string::npos);
  EXPECT_NE(cut_error(kBase, "block.height", "5 mm").find("at least 10 particle radii"),
            std::string::npos);
  EXPECT_NE(cut_error(kBase, "block.bottom_layer", "-1 mm").find("block.bottom_layer"),
            std::string::npos);
  // 8 mm deep: 24 mm of free rock below the surface, so a 20 mm bottom layer leaves too little.
  const std::string thick = cut_error(kBase, "block.bottom_layer", "20 mm");
  EXPECT_NE(thick.find("block.bottom_layer"), std::string::npos) << thick;
  EXPECT_NE(thick.find("at least 0.044"), std::string::npos) << thick;
  const std::string no_tool = "rock: {params: x.yaml}\nblock: {}\nmotion: {}\n";
  EXPECT_NE(cut_error(no_tool, "", "").find("tool"), std::string::npos);
  EXPECT_NE(cut_error(kBase, "rock.params", "missing.yaml").find("exactly one of"),
            std::string::npos);
  std::string stl = kBase;
  stl.replace(stl.find("tool: {type: pick}"), 18, "tool: {type: stl, file: nowhere.stl}");
  EXPECT_NE(cut_error(stl, "", "").find("not found"), std::string::npos);
}

TEST(CutScene, ThickerHeldBottomHoldsEverySphereBelowItOnTheSamePacking) {
  // block.bottom_layer moves the held bottom up without changing the packing, so that two
  // bottoms can be compared on identical rock above them.
  auto scene = [](const std::string& bottom_layer) {
    io::ConfigNode root(YAML::Load(kBase), "case.yaml", "");
    if (!bottom_layer.empty()) root.set("block.bottom_layer", bottom_layer);
    return cutting::make_cut_scene(cutting::read_cut_config(root));
  };
  const auto usual = scene("");
  const auto thick = scene("14 mm");
  EXPECT_DOUBLE_EQ(usual.bottom_layer, usual.held_layer);
  EXPECT_DOUBLE_EQ(thick.bottom_layer, 14e-3);
  EXPECT_DOUBLE_EQ(thick.held_layer, usual.held_layer);
  const auto& a = usual.simulation->particles();
  const auto& b = thick.simulation->particles();
  ASSERT_EQ(a.size(), b.size());
  int newly_held = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]);
    const bool below = b.position[i].z() - b.radius[i] < 14e-3;
    EXPECT_EQ(b.fixed[i], a.fixed[i] || below) << "sphere " << i;
    newly_held += b.fixed[i] && !a.fixed[i];
  }
  EXPECT_GT(newly_held, 100);
  EXPECT_EQ(thick.fixed, usual.fixed + newly_held);
}

TEST(CutScene, AbsorbingBoundaryTiesTheLayersThatHeldOnesHoldWithEachFacesImpedance) {
  auto scene = [](const std::string& boundary) {
    io::ConfigNode root(YAML::Load(kBase), "case.yaml", "");
    root.set("block.boundary", boundary);
    root.set("rock.E", "20 GPa");
    root.set("rock.nu", "0.25");
    return cutting::make_cut_scene(cutting::read_cut_config(root));
  };
  const auto held = scene("held");
  const auto absorbing = scene("absorbing");
  const auto& h = held.simulation->particles();
  const auto& s = *absorbing.simulation;
  EXPECT_EQ(held.simulation->anchor_count(), 0);
  EXPECT_EQ(absorbing.fixed, 0);
  ASSERT_EQ(s.anchor_count(), held.fixed);
  Vec3 damping = Vec3::Zero(), stiffness = Vec3::Zero();
  for (int k = 0; k < s.anchor_count(); ++k) {
    const auto [a, p] = s.anchor(k);
    EXPECT_TRUE(h.fixed[a]) << "sphere " << a << " is anchored but not held in the held scene";
    damping += p.damping;
    stiffness += p.stiffness;
  }
  // Each face's totals, shared among its layer: along z the bottom's normal dashpot and the
  // sides' and far end's shear dashpots; along x the far end's normal one, the others' shear.
  const double rho = 2500.0 * absorbing.solid_fraction, L = 0.08, W = 0.08, H = 0.04;
  const double groove = H - 0.008, side = 0.5 * W, far = 0.5 * L;
  auto face = [&](double area, double distance) {
    return kernel::viscoelastic_face(20e9, 0.25, rho, area, distance);
  };
  const auto bottom = face(L * W, groove), sides = face(L * H, side), end = face(W * H, far);
  EXPECT_NEAR(damping.z(), bottom.c_normal + 2 * sides.c_shear + end.c_shear, 1e-9 * damping.z());
  EXPECT_NEAR(damping.x(), bottom.c_shear + 2 * sides.c_shear + end.c_normal, 1e-9 * damping.x());
  EXPECT_NEAR(damping.y(), bottom.c_shear + 2 * sides.c_normal + end.c_shear, 1e-9 * damping.y());
  EXPECT_NEAR(stiffness.z(), bottom.k_normal + 2 * sides.k_shear + end.k_shear,
              1e-9 * stiffness.z());
  // Without E and nu (an inline material, no verified means) the boundary cannot be sized.
  const std::string error = cut_error(kBase, "block.boundary", "absorbing");
  EXPECT_NE(error.find("rock.E"), std::string::npos) << error;
  EXPECT_NE(cut_error(kBase, "block.boundary", "soft").find("block.boundary"), std::string::npos);
}

TEST(CutScene, SlitRockKeepsItsBondedPairsAndSlitsTheDrawnFraction) {
  auto scene = [](const std::string& slit) {
    io::ConfigNode root(YAML::Load(kBase), "case.yaml", "");
    root.set("rock.bond_gap", "0.8");
    if (!slit.empty()) root.set("rock.slit_fraction", slit);
    return cutting::make_cut_scene(cutting::read_cut_config(root));
  };
  const auto bonded = scene("");
  const auto slit = scene("0.7");
  const auto& a = *bonded.simulation;
  const auto& b = *slit.simulation;
  ASSERT_EQ(a.bond_count(), b.bond_count());  // the same pairs, bonded or slit
  EXPECT_EQ(a.intact_bond_count(), a.bond_count());
  const double kept = static_cast<double>(b.intact_bond_count()) / b.bond_count();
  EXPECT_NEAR(kept, 0.3, 4.0 * std::sqrt(0.21 / b.bond_count()));
  EXPECT_EQ(bonded.slit_pairs, 0);
  EXPECT_EQ(slit.slit_pairs, b.bond_count() - b.intact_bond_count());  // reported in RESULT.yaml
  EXPECT_NE(cut_error(kBase, "rock.slit_fraction", "1").find("rock.slit_fraction"),
            std::string::npos);
}

TEST(Chips, ClustersCutOffFromTheHeldBlockAreChipsAndLoneSpheresDebris) {
  kernel::Particles p;
  for (int k = 0; k < 4; ++k) p.add(Vec3(2e-3 * k, 0, 0), 1e-3, 2500);     // held chain
  for (int k = 0; k < 3; ++k) p.add(Vec3(2e-3 * k, 0, 0.01), 1e-3, 2500);  // free triplet
  p.add(Vec3(0, 0, 0.02), 1e-3, 2500);                                     // a loose sphere
  std::vector<unsigned char> held(p.size(), 0);
  held[0] = 1;
  kernel::SimulationOptions o;
  o.bond = {1e6, 4e5, 50, 40, 0};
  kernel::Simulation s(std::move(p), o);
  for (int k = 0; k < 3; ++k) s.add_bond(k, k + 1);
  s.add_bond(4, 5);
  s.add_bond(5, 6);
  const auto r = cutting::find_chips(s, held, 0.6);
  ASSERT_EQ(r.chips.size(), 1u);
  EXPECT_EQ(r.chips[0].particles, 3);
  EXPECT_EQ(r.debris, 1);
  EXPECT_NEAR(r.chips[0].centroid.x(), 2e-3, 1e-15);
  const double v = 4.0 / 3.0 * std::numbers::pi * 1e-9;
  EXPECT_NEAR(r.detached_volume, 4 * v / 0.6, 1e-20);
  EXPECT_NEAR(r.chips[0].equivalent_diameter, std::cbrt(6 * 3 * v / 0.6 / std::numbers::pi), 1e-15);
}

TEST(DamageZone, SpreadAndClearanceOfHandPlacedBreaks) {
  // Twenty breaks at 1, 2, ..., 20 mm from the nearer of two tracks (odd ones outside the
  // track at y = 30 mm, even ones outside y = 0) and as deep below the 40 mm surface; 150 mm
  // wide block, 8 mm held layers.
  std::vector<kernel::BondBreak> breaks;
  for (int k = 1; k <= 20; ++k) {
    const double y = k % 2 ? 30e-3 + 1e-3 * k : -1e-3 * k, z = 40e-3 - 1e-3 * k;
    breaks.push_back({0.0, Vec3(0, y, z), kernel::BondFailure::kTensile, 0, 1});
  }
  cutting::BlockConfig block;
  block.width = 150e-3;
  block.height = 40e-3;
  const std::vector<double> tracks{0.0, 30e-3};
  const auto d = cutting::measure_damage_zone(breaks, tracks, block, 8e-3, 8e-3);
  EXPECT_EQ(d.breaks, 20);
  EXPECT_NEAR(d.lateral_p95, 19e-3, 1e-15);  // the 19th of 20 by nearest rank
  EXPECT_NEAR(d.lateral_max, 20e-3, 1e-15);
  EXPECT_NEAR(d.depth_p95, 19e-3, 1e-15);
  EXPECT_NEAR(d.depth_max, 20e-3, 1e-15);
  EXPECT_NEAR(d.side_clearance, 75e-3 - 8e-3 - 49e-3, 1e-15);  // outermost: y = 49 mm
  EXPECT_NEAR(d.bottom_clearance, 20e-3 - 8e-3, 1e-15);
  block.hold_sides = false;  // then measured to the free face
  EXPECT_NEAR(cutting::measure_damage_zone(breaks, tracks, block, 8e-3, 8e-3).side_clearance,
              75e-3 - 49e-3, 1e-15);
  // A thicker held bottom (block.bottom_layer) is measured from its own top.
  EXPECT_NEAR(cutting::measure_damage_zone(breaks, tracks, block, 8e-3, 15e-3).bottom_clearance,
              20e-3 - 15e-3, 1e-15);
  const auto none = cutting::measure_damage_zone({}, tracks, block, 8e-3, 8e-3);
  EXPECT_EQ(none.breaks, 0);
  EXPECT_EQ(none.lateral_max, 0.0);
}

TEST(Sleep, AsleepSpheresSkipWorkWithoutChangingTheAwakeOnes) {
  // Two bonded chains far apart; one is pulled. Putting the other to sleep must leave the
  // pulled chain's motion bit-identical and the sleeping chain exactly where it was.
  auto make = [] {
    kernel::Particles p;
    for (int k = 0; k < 6; ++k) p.add(Vec3(2e-3 * k, 0, 0), 1e-3, 2500);
    for (int k = 0; k < 6; ++k) p.add(Vec3(2e-3 * k, 0.05, 0), 1e-3, 2500);
    p.velocity[5] = Vec3(0.05, 0, 0);
    p.velocity[11] = Vec3(0.0, 0.01, 0);
    kernel::SimulationOptions o;
    o.bond = {1e6, 4e5, 50, 40, 0};
    auto s = std::make_unique<kernel::Simulation>(std::move(p), o);
    s->bond_neighbours(0.1);
    return s;
  };
  auto reference = make();
  auto sleeping = make();
  std::vector<unsigned char> awake(12, 1);
  for (int k = 6; k < 12; ++k) awake[k] = 0;
  sleeping->set_awake(awake);
  const Vec3 start = sleeping->particles().position[11];
  reference->run(3000);
  sleeping->run(3000);
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(sleeping->particles().position[k], reference->particles().position[k]) << k;
  EXPECT_EQ(sleeping->particles().position[11], start);
  EXPECT_EQ(sleeping->asleep_count(), 6);
  EXPECT_EQ(sleeping->energy().frozen(), 0.0);  // asleep before the first step: nothing lost
  EXPECT_LT(std::abs(sleeping->energy().balance_error()), 1e-3);
}

TEST(Sleep, ThreadCountDoesNotChangeAPartlySleepingBlock) {
  // The loops that skip sleepers split the arrays between threads; each iteration writes only
  // its own entries, so 1 and 2 threads must agree bit for bit.
  auto run = [](int threads) {
    kernel::Particles p;
    for (int x = 0; x < 12; ++x)
      for (int y = 0; y < 10; ++y)
        for (int z = 0; z < 10; ++z) p.add(Vec3(2e-3 * x, 2e-3 * y, 2e-3 * z), 1e-3, 2500);
    for (std::size_t a = 0; a < p.size(); ++a)
      if (p.position[a].x() < 1e-3) p.velocity[a] = Vec3(-0.2, 0.05 * (a % 3), 0.0);
    kernel::SimulationOptions o;
    o.bond = {1e6, 4e5, 0.05, 0.04, 0};
    o.parallel_threshold = 0;  // parallel loops even for this small block
    kernel::Simulation s(std::move(p), o);
    s.bond_neighbours(0.1);
    std::vector<unsigned char> awake(s.particles().size());
    for (std::size_t a = 0; a < awake.size(); ++a)
      awake[a] = s.particles().position[a].x() < 1.1e-2;  // half the block sleeps
    s.set_awake(awake);
    omp_set_num_threads(threads);
    s.run(2000);
    EXPECT_LT(s.intact_bond_count(), s.bond_count());  // the pulled face broke bonds
    return std::make_tuple(s.particles().position, s.intact_bond_count(), s.asleep_count());
  };
  const int threads = omp_get_max_threads();
  const auto one = run(1);
  const auto two = run(2);
  omp_set_num_threads(threads);
  EXPECT_GT(std::get<2>(one), 0);
  EXPECT_EQ(std::get<1>(one), std::get<1>(two));
  EXPECT_EQ(std::get<2>(one), std::get<2>(two));
  ASSERT_EQ(std::get<0>(one).size(), std::get<0>(two).size());
  for (std::size_t a = 0; a < std::get<0>(one).size(); ++a)
    ASSERT_EQ(std::get<0>(one)[a], std::get<0>(two)[a]) << a;
}

TEST(Sleep, HeldSpheresAsleepChangeNothing) {
  // The cutting scenes put their held layers to sleep (cutting/cut_run.cpp): held spheres never
  // move, so the bonds and contacts between two of them keep their force and only the held
  // spheres feel it. Every free sphere must follow the same path to the bit, and the same
  // bonds must break at the same instants, as when all pairs are computed.
  auto run = [](bool held_asleep) {
    kernel::Particles p;
    for (int x = 0; x < 12; ++x)
      for (int y = 0; y < 8; ++y)
        for (int z = 0; z < 8; ++z) p.add(Vec3(2e-3 * x, 2e-3 * y, 1.99e-3 * z), 1e-3, 2500);
    for (std::size_t a = 0; a < p.size(); ++a) {
      p.fixed[a] = p.position[a].z() < 3e-3 || p.position[a].y() < 1e-3;  // base and one side
      if (p.position[a].x() > 21e-3 && !p.fixed[a]) p.velocity[a] = Vec3(0.3, 0.02, 0.1);
    }
    kernel::SimulationOptions o;
    o.bond = {1e6, 4e5, 0.05, 0.04, 0};
    kernel::Simulation s(std::move(p), o);
    s.bond_neighbours(0.1);  // and the 1.99 mm rows overlap: held-held contacts carry force
    if (held_asleep) {
      std::vector<unsigned char> awake(s.particles().size());
      for (std::size_t a = 0; a < awake.size(); ++a) awake[a] = !s.particles().fixed[a];
      s.set_awake(awake);
    }
    s.run(3000);
    std::vector<std::tuple<double, int, int>> breaks;  // when and which pair
    for (const auto& b : s.breaks()) breaks.emplace_back(b.time, b.i, b.j);
    return std::make_tuple(s.particles().position, s.particles().velocity, s.intact_bond_count(),
                           breaks, s.asleep_count());
  };
  const auto computed = run(false);
  const auto asleep = run(true);
  EXPECT_EQ(std::get<4>(computed), 0);
  EXPECT_EQ(std::get<4>(asleep), 264);           // two base layers and one side, 8 x 12 + 2 x 84
  EXPECT_GT(std::get<3>(computed).size(), 20u);  // the pulled end tore bonds
  EXPECT_EQ(std::get<2>(asleep), std::get<2>(computed));
  EXPECT_EQ(std::get<3>(asleep), std::get<3>(computed));
  for (std::size_t a = 0; a < std::get<0>(computed).size(); ++a) {
    ASSERT_EQ(std::get<0>(asleep)[a], std::get<0>(computed)[a]) << a;
    ASSERT_EQ(std::get<1>(asleep)[a], std::get<1>(computed)[a]) << a;
  }
}

TEST(CutFrame, DrumTipIsTheVertexFarthestFromTheAxisWhereverTheDrumHasTurned) {
  // An apex 1 m from the axis and a wide base 0.94 m from it: past about 30 degrees of turn a
  // base corner is the lowest vertex, yet the apex still sweeps the largest circle.
  kernel::Tool tool;
  tool.pivot = Vec3(0.0, 0.3, 0.0);
  tool.axis = Vec3::UnitY();
  const std::vector<Vec3> body = {{0.0, 0.0, -1.0}, {0.8, 0.1, -0.5}, {-0.8, -0.1, -0.5}};
  for (double turn : {0.0, 20.0, 45.0, 70.0}) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(turn * kDeg, tool.axis).toRotationMatrix();
    tool.vertices.clear();
    for (const auto& v : body) tool.vertices.push_back(tool.pivot + r * v);
    EXPECT_LT((cutting::drum_tip(tool) - tool.vertices[0]).norm(), 1e-12) << turn;
    if (turn == 45.0) {
      const auto lowest = std::min_element(tool.vertices.begin(), tool.vertices.end(),
                                           [](auto& a, auto& b) { return a.z() < b.z(); });
      EXPECT_NE(lowest - tool.vertices.begin(), 0);  // the case the lowest vertex got wrong
    }
  }
}

TEST(RemoveFromPlay, RemovedSpheresTouchNothingAndTheirEnergyIsBooked) {
  // Two overlapping unbonded spheres pushing apart; the second is taken out of play. From then
  // on the first feels nothing (coasts at constant speed: no damping), the second stays put,
  // and the energy it held (kinetic and the contact's) is booked as swept: the balance holds.
  kernel::Particles p = sphere_pair(Vec3(1.9e-3, 0, 0));
  p.velocity[1] = Vec3(0, 0.01, 0);
  kernel::SimulationOptions o = undamped_pair_options();
  o.time_step_safety = 0.01;  // the pair is still pressed together after a few steps
  kernel::Simulation s(std::move(p), o);
  s.run(5);
  const double kinetic_before = s.energy().kinetic;
  const double error_before = s.energy().balance_error();
  const double contact_before = s.contact_energy();
  ASSERT_GT(contact_before, 0.0);
  s.remove_from_play({1});
  EXPECT_EQ(s.removed_count(), 1);
  EXPECT_EQ(s.contact_energy(), 0.0);
  EXPECT_GT(s.energy().swept, contact_before);
  EXPECT_LT(s.energy().swept, contact_before + kinetic_before);
  EXPECT_EQ(s.energy().asleep + s.energy().escaped, 0.0);  // the other two ways stay apart
  const Vec3 where = s.particles().position[1];
  s.run(1);
  const Vec3 coasting = s.particles().velocity[0];
  s.run(500);
  EXPECT_EQ(s.particles().position[1], where);
  EXPECT_EQ(s.particles().velocity[0], coasting);
  EXPECT_NEAR(s.energy().balance_error(), error_before, 1e-6) << error_before;
  EXPECT_THROW(s.remove_from_play({7}), std::invalid_argument);
}

TEST(EnergyBudget, ASpherePutToSleepBooksItsKineticEnergyAsAsleep) {
  // A lone sphere translating and spinning (no contacts, no damping) is put to sleep: all its
  // kinetic energy moves to `asleep`, nothing to the other two frozen items.
  kernel::Particles p = sphere_pair(Vec3(0.01, 0, 0));
  p.velocity[0] = Vec3(0.3, -0.1, 0.2);
  p.angular_velocity[0] = Vec3(0, 50, 0);
  kernel::Simulation s(std::move(p), undamped_pair_options());
  s.run(10);
  const double kinetic = s.energy().kinetic;
  ASSERT_GT(kinetic, 0.0);
  s.set_awake({0, 1});
  const auto e = s.energy();
  EXPECT_NEAR(e.asleep, kinetic, 1e-12 * kinetic);
  EXPECT_EQ(e.escaped + e.swept, 0.0);
  EXPECT_EQ(e.kinetic, 0.0);
  EXPECT_NEAR(e.balance_error(), 0.0, 1e-9);
}

TEST(EnergyBudget, ASphereLeavingTheDomainIsFrozenAndBookedAsEscaped) {
  // With freeze_escaped a sphere coasting out of the domain stops where it crossed, counts as
  // escaped, and its kinetic energy is booked as `escaped`: the balance still closes.
  kernel::Particles p = sphere_pair(Vec3(8e-3, 0, 0));
  p.velocity[1] = Vec3(2.0, 0, 0);
  kernel::SimulationOptions o = undamped_pair_options();
  o.domain = Eigen::AlignedBox3d(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01));
  o.freeze_escaped = true;
  o.max_escaped_fraction = 0.5;  // one sphere of two may leave
  kernel::Simulation s(std::move(p), o);
  s.run(1);
  const double kinetic = s.energy().kinetic;
  for (int k = 0; k < 1000 && s.escaped_count() == 0; ++k) s.run(10);
  ASSERT_EQ(s.escaped_count(), 1);
  const auto e = s.energy();
  EXPECT_NEAR(e.escaped, kinetic, 1e-12 * kinetic);  // no force acted: the speed never changed
  EXPECT_EQ(e.asleep + e.swept, 0.0);
  EXPECT_NEAR(e.balance_error(), 0.0, 1e-9);
  const Vec3 where = s.particles().position[1];
  EXPECT_GT(where.x(), 0.01);
  s.run(100);
  EXPECT_EQ(s.particles().position[1], where);
}
