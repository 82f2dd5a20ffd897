// Rigid tools: closest-point geometry on faces, edges and vertices, the sphere-tool contact
// law through the kernel (normal spring, Coulomb slip, elastic rebound), the critical time
// step, the generated pick and disc meshes, prescribed and free-rolling kinematics, STL I/O.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "io/errors.hpp"
#include "io/stl_file.hpp"
#include "kernel/simulation.hpp"
#include "kernel/sphere_mesh_contact.hpp"
#include "kernel/tool_shapes.hpp"
#include "test_helpers.hpp"

using namespace rockdem::kernel;

namespace {

constexpr double kRadius = 1e-3, kDensity = 2500.0, kKn = 1e6;

// An axis-aligned cube [0, a]^3 with outward facets.
TriangleMesh cube(double a) {
  TriangleMesh m;
  for (int v = 0; v < 8; ++v) m.vertices.push_back(a * Vec3(v & 1, (v >> 1) & 1, (v >> 2) & 1));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.facets.push_back({q[0], q[1], q[2]});
    m.facets.push_back({q[0], q[2], q[3]});
  }
  return m;
}

SimulationOptions options(double friction = 0.5) {
  SimulationOptions o;
  o.bond = {kKn, 0.4 * kKn, 50.0, 40.0, 0.0};
  o.friction = friction;
  o.local_damping = 0.0;
  return o;
}

Tool cube_tool(double k, double friction) {
  Tool t;
  t.mesh = cube(10 * kRadius);
  t.stiffness = k;
  t.shear_stiffness = 0.4 * k;
  t.friction = friction;
  return t;
}

// One held sphere whose centre is at x, next to the 10 mm cube tool; returns the force on it.
Vec3 force_on_held_sphere(const Vec3& x) {
  Particles p;
  p.add(x, kRadius, kDensity);
  p.fixed = {1};
  Simulation s(std::move(p), options());
  s.add_tool(cube_tool(kKn, 0.5));
  s.step();
  return s.particles().force[0];
}

}  // namespace

TEST(TriangleGeometry, ClosestPointFindsFaceEdgesAndVertices) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  auto q = closest_point_on_triangle(Vec3(0.2, 0.2, 1), a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::kFace);
  EXPECT_NEAR((q.point - Vec3(0.2, 0.2, 0)).norm(), 0.0, 1e-15);
  q = closest_point_on_triangle(Vec3(0.5, -1, 0.3), a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::kEdgeAB);
  EXPECT_NEAR((q.point - Vec3(0.5, 0, 0)).norm(), 0.0, 1e-15);
  q = closest_point_on_triangle(Vec3(1, 1, 0), a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::kEdgeBC);
  EXPECT_NEAR((q.point - Vec3(0.5, 0.5, 0)).norm(), 0.0, 1e-15);
  q = closest_point_on_triangle(Vec3(-1, -1, 2), a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::kVertexA);
  q = closest_point_on_triangle(Vec3(3, -0.5, 0), a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::kVertexB);
  q = closest_point_on_triangle(Vec3(-0.1, 4, 0), a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::kVertexC);
}

TEST(ToolContact, FaceEdgeAndVertexPushAlongTheShortestLineWithKTimesOverlap) {
  const double a = 10 * kRadius, overlap = 0.1 * kRadius, d = kRadius - overlap;
  // Face: above the top face's centre (the face is split in two facets along a diagonal).
  Vec3 f = force_on_held_sphere(Vec3(0.3 * a, 0.6 * a, a + d));
  EXPECT_NEAR(f.z(), kKn * overlap, 1e-9 * kKn * overlap);
  EXPECT_NEAR(f.head<2>().norm(), 0.0, 1e-12);
  // On the diagonal shared by the two top facets: still one contact, not two.
  f = force_on_held_sphere(Vec3(0.5 * a, 0.5 * a, a + d));
  EXPECT_NEAR(f.norm(), kKn * overlap, 1e-9 * kKn * overlap);
  // Edge between the top and the +x face, approached at 45 degrees.
  const Vec3 edge_dir = Vec3(1, 0, 1).normalized();
  f = force_on_held_sphere(Vec3(a, 0.5 * a, a) + d * edge_dir);
  EXPECT_NEAR(f.norm(), kKn * overlap, 1e-9 * kKn * overlap);
  EXPECT_NEAR(f.normalized().dot(edge_dir), 1.0, 1e-12);
  // Corner vertex, approached along the body diagonal: six facets meet there.
  const Vec3 corner_dir = Vec3(1, 1, 1).normalized();
  f = force_on_held_sphere(Vec3(a, a, a) + d * corner_dir);
  EXPECT_NEAR(f.norm(), kKn * overlap, 1e-9 * kKn * overlap);
  EXPECT_NEAR(f.normalized().dot(corner_dir), 1.0, 1e-12);
  // Just out of reach: no force.
  f = force_on_held_sphere(Vec3(a, a, a) + 1.01 * kRadius * corner_dir);
  EXPECT_EQ(f.norm(), 0.0);
}

TEST(ToolContact, SharpApexPushesOutwardFromEveryDirectionOfItsNormalCone) {
  // A 30-deg cone's apex: 24 facets meet there at exterior angles far over 90 deg. A sphere
  // touching the apex from any direction of its normal cone is outside; the force is k x
  // overlap along that direction (testing one facet alone would call it inside).
  PickShape shape;
  shape.cone_angle = 30 * std::numbers::pi / 180;
  shape.tip_radius = 0.0;
  const double overlap = 0.1 * kRadius;
  for (double beta : {0.0, 30.0, 60.0, 70.0})
    for (double phi : {0.0, 100.0, 200.0, 300.0}) {
      const double b = beta * std::numbers::pi / 180, f = phi * std::numbers::pi / 180;
      const Vec3 dir(std::sin(b) * std::cos(f), std::sin(b) * std::sin(f), -std::cos(b));
      Particles p;
      p.add((kRadius - overlap) * dir, kRadius, kDensity);
      p.fixed = {1};
      Simulation s(std::move(p), options());
      Tool t;
      t.mesh = make_pick(shape);
      t.stiffness = kKn;
      t.shear_stiffness = 0.4 * kKn;
      s.add_tool(t);
      s.step();
      const Vec3 force = s.particles().force[0];
      EXPECT_NEAR(force.norm(), kKn * overlap, 1e-6 * kKn * overlap) << beta << " " << phi;
      EXPECT_NEAR(force.normalized().dot(dir), 1.0, 1e-9) << beta << " " << phi;
    }
}

TEST(ToolContact, SlidingToolPullsTheSphereWithMuTimesTheNormalForce) {
  // A held sphere pressed onto the top face; the tool slides along x under it.
  const double a = 10 * kRadius, overlap = 0.05 * kRadius, mu = 0.4;
  Particles p;
  p.add(Vec3(0.5 * a, 0.5 * a, a + kRadius - overlap), kRadius, kDensity);
  p.fixed = {1};
  Simulation s(std::move(p), options());
  Tool t = cube_tool(kKn, mu);
  t.velocity = Vec3(0.01, 0, 0);
  const int k = s.add_tool(t);
  double tangential = 0.0;
  for (int n = 0; n < 2000; ++n) {
    s.step();
    tangential = s.particles().force[0].x();
    const double expected_stick =
        std::min(mu * kKn * overlap, 0.4 * kKn * t.velocity.x() * s.time() * (1 + 1e-9));
    ASSERT_LE(tangential, expected_stick + 1e-12);
  }
  EXPECT_NEAR(tangential, mu * kKn * overlap, 1e-9 * kKn * overlap);  // sliding: Coulomb
  EXPECT_NEAR(s.tool(k).reaction.x(), -tangential, 1e-12);
  EXPECT_GT(s.energy().friction, 0.0);
}

TEST(ToolContact, SphereDroppedOnAFaceReboundsElasticallyAfterHalfAPeriod) {
  // No damping: the speed is restored and the contact lasts pi sqrt(m / k).
  const double a = 10 * kRadius, speed = 0.05;
  Particles p;
  p.add(Vec3(0.5 * a, 0.5 * a, a + 1.01 * kRadius), kRadius, kDensity);
  p.velocity[0] = Vec3(0, 0, -speed);
  const double m = p.mass[0];
  SimulationOptions o = options(0.0);
  o.fixed_time_step = 0.01 * std::sqrt(m / kKn);  // resolve the short impact finely
  Simulation s(std::move(p), o);
  s.add_tool(cube_tool(kKn, 0.0));
  double first = -1, last = -1;
  for (int n = 0; n < 100000; ++n) {
    s.step();
    const bool touching = s.tool(0).touching > 0;
    if (touching && first < 0) first = s.time();
    if (touching) last = s.time();
    if (!touching && first > 0) break;
  }
  EXPECT_NEAR(s.particles().velocity[0].z(), speed, 2e-3 * speed);
  const double period_half = std::numbers::pi * std::sqrt(m / kKn);
  EXPECT_NEAR(last - first, period_half, 3 * s.time_step());
  EXPECT_LT(std::abs(s.energy().balance_error()), 1e-3);
}

TEST(ToolContact, CriticalTimeStepIncludesTheToolStiffness) {
  auto dt_with_tool = [](double k_tool) {
    Particles p;
    p.add(Vec3(5e-3, 5e-3, 10e-3 + 0.95e-3), kRadius, kDensity);
    Simulation s(std::move(p), options());
    s.add_tool(cube_tool(k_tool, 0.5));
    s.step();
    return s.critical_time_step();
  };
  const double soft = dt_with_tool(kKn), stiff = dt_with_tool(100 * kKn);
  // A lone sphere on the tool: dt_cr = 2 / omega with omega^2 = k_n / m (normal mode).
  EXPECT_NEAR(soft / stiff, 10.0, 1e-6);
}

TEST(ToolContact, TooFastToolStopsTheRunWithAMessage) {
  Particles p;
  p.add(Vec3(0.02, 0, 0), kRadius, kDensity);
  p.add(Vec3(0.02, 0.0025, 0), kRadius, kDensity);
  Simulation s(std::move(p), options());
  Tool t = cube_tool(kKn, 0.5);
  t.velocity = Vec3(1e5, 0, 0);
  s.add_tool(t);
  try {
    s.run(10);
    FAIL() << "no error";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("half the Verlet skin"), std::string::npos) << e.what();
  }
}

TEST(ToolContact, SphereDeeperThanTheOverlapLimitStopsTheRunWithAMessage) {
  // A held sphere on the top face, the tool driven up into it: the overlap grows by 0.1 % of
  // the radius a step, and the run stops once it passes the limit (half the radius by
  // default), not before. The tool keeps the deepest overlap it has seen.
  for (const double limit : {0.5, 0.2}) {
    const double a = 10 * kRadius;
    Particles p;
    p.add(Vec3(0.5 * a, 0.5 * a, a + kRadius), kRadius, kDensity);
    p.fixed = {1};
    SimulationOptions o = options();
    o.fixed_time_step = 1e-4;
    Simulation s(std::move(p), o);
    Tool t = cube_tool(kKn, 0.5);
    if (limit != 0.5) t.overlap_limit = limit;
    t.velocity = Vec3(0, 0, 1e-3 * kRadius / o.fixed_time_step);
    s.add_tool(t);
    double deepest = 0.0;
    try {
      for (int n = 0; n < 1000; ++n) {
        s.step();
        deepest = std::max(deepest, s.particles().force[0].z() / kKn);
        EXPECT_NEAR(s.tool(0).deepest_overlap, deepest / kRadius, 1e-12) << "step " << n;
      }
      FAIL() << "no error at limit " << limit;
    } catch (const InstabilityError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("deep in the tool"), std::string::npos) << what;
      EXPECT_NE(what.find("raise tool.stiffness"), std::string::npos) << what;
    }
    EXPECT_GT(deepest, (limit - 0.01) * kRadius) << "limit " << limit;
    EXPECT_LE(deepest, limit * kRadius) << "limit " << limit;
    EXPECT_GT(s.tool(0).deepest_overlap, limit) << "the stopping step counts";
  }
}

TEST(ToolContact, OverlapLimitOutsideZeroToOneIsRefused) {
  Particles p;
  p.add(Vec3(5, 5, 5), kRadius, kDensity);
  Simulation s(std::move(p), options());
  for (const double bad : {0.0, -0.1, 1.5}) {
    Tool t = cube_tool(kKn, 0.5);
    t.overlap_limit = bad;
    EXPECT_THROW(s.add_tool(t), std::invalid_argument) << bad;
  }
}

TEST(ToolKinematics, RotatingToolMovesItsSurfaceRigidlyAboutThePivot) {
  // A drum pick: pivot at the drum centre, a quarter turn in (pi/2)/omega.
  Particles p;
  p.add(Vec3(5, 5, 5), kRadius, kDensity);  // far away: nothing touches
  SimulationOptions o = options();
  o.fixed_time_step = 1e-4;
  Simulation s(std::move(p), o);
  Tool t = cube_tool(kKn, 0.5);
  t.pivot_start = t.pivot = Vec3(0, 0, 0.1);  // 0.1 m above the cube
  t.axis = Vec3::UnitY();
  t.angular_speed = 2.0;
  const int k = s.add_tool(t);
  s.step();
  const double dt = s.time_step();
  const long steps = std::lround(0.5 * std::numbers::pi / 2.0 / dt);
  s.run(steps - 1);
  const Tool& moved = s.tool(k);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(2.0 * s.time(), Vec3::UnitY()).toRotationMatrix();
  for (std::size_t v = 0; v < moved.vertices.size(); ++v)
    EXPECT_NEAR(
        (moved.vertices[v] - (Vec3(0, 0, 0.1) + r * (t.mesh.vertices[v] - t.pivot_start))).norm(),
        0.0, 1e-12);
  EXPECT_NEAR((moved.velocity_at(moved.vertices[0]) -
               2.0 * Vec3::UnitY().cross(moved.vertices[0] - moved.pivot))
                  .norm(),
              0.0, 1e-12);
}

TEST(ToolKinematics, PlacingAToolRestartsItsPoseAndContactHistory) {
  // A new cutting pass: the sliding cube of the Coulomb test, stopped and placed anew where
  // it was, must press with the same normal force and no remembered shear.
  const double a = 10 * kRadius, overlap = 0.05 * kRadius;
  Particles p;
  p.add(Vec3(0.5 * a, 0.5 * a, a + kRadius - overlap), kRadius, kDensity);
  p.fixed = {1};
  Simulation s(std::move(p), options());
  Tool t = cube_tool(kKn, 0.4);
  t.velocity = Vec3(0.01, 0, 0);
  t.axis = Vec3::UnitY();
  t.angular_speed = 1e-3;
  const int k = s.add_tool(t);
  s.run(500);
  ASSERT_GT(s.particles().force[0].x(), 0.0);  // shear built up
  ASSERT_GT(s.tool(k).angle, 0.0);
  const double work = s.tool(k).work;
  Tool start = cube_tool(kKn, 0.4);
  s.place_tool(k, start);
  EXPECT_EQ(s.tool(k).angle, 0.0);
  EXPECT_EQ(s.tool(k).pivot, start.pivot_start);  // it had moved with the velocity
  EXPECT_EQ(s.tool(k).vertices, start.mesh.vertices);
  EXPECT_EQ(s.tool(k).work, work);  // the run's bookkeeping carries on
  s.step();
  EXPECT_EQ(s.particles().force[0].x(), 0.0);
  EXPECT_NEAR(s.particles().force[0].z(), kKn * overlap, 1e-9 * kKn * overlap);
  start.mesh.facets.pop_back();  // open
  EXPECT_THROW(s.place_tool(k, start), std::invalid_argument);
}

TEST(ToolKinematics, FreeRollingDiscIsSpunUpByFrictionUntilItRolls) {
  // A disc dragged across a bed of held spheres with friction starts to turn; its spin
  // approaches the rolling speed v / R.
  DiscShape shape;
  shape.diameter = 0.05;
  shape.tip_width = 4e-3;
  shape.edge_radius = 1e-3;
  shape.hub_width = 12e-3;
  shape.segments = 90;
  Particles p;
  for (int n = 0; n < 200; ++n) p.add(Vec3(-0.1 + 2e-3 * n, 0, -kRadius), kRadius, kDensity);
  p.fixed.assign(p.size(), 1);
  SimulationOptions o = options();
  o.local_damping = 0.0;
  Simulation s(std::move(p), o);
  Tool t;
  t.mesh = make_disc(shape);
  const double R = 0.5 * shape.diameter, overlap = 0.05 * kRadius;
  t.mesh.transform(Eigen::Matrix3d::Identity(), Vec3(-0.08, 0, R - overlap));
  t.pivot_start = t.pivot = Vec3(-0.08, 0, R - overlap);
  t.axis = Vec3::UnitY();
  t.velocity = Vec3(0.5, 0, 0);
  t.stiffness = kKn;
  t.shear_stiffness = 0.4 * kKn;
  t.friction = 0.5;
  t.free_rolling = true;
  t.rolling_inertia = 1e-6;
  const int k = s.add_tool(t);
  for (int n = 0; n < 200000 && s.tool(k).pivot.x() < 0.05; ++n) s.step();
  // Rolling in +x about +y: the bottom point moves backward, so the spin about +y is positive.
  EXPECT_NEAR(s.tool(k).angular_speed, 0.5 / R, 0.05 * 0.5 / R);
}

TEST(ToolShapes, PickAndDiscAreClosedWithTheVolumeOfTheirProfiles) {
  PickShape pick;
  const TriangleMesh m = make_pick(pick);
  EXPECT_EQ(m.closedness_problem(), "");
  // Cylinders and cones of the profile (tip rounding neglected): polygon error ~ 1.1 %.
  const double ri = 0.5 * pick.insert_diameter, rs = 0.5 * pick.shank_diameter;
  const double cone = ri / std::tan(0.5 * pick.cone_angle), shoulder = rs - ri;
  const double v_exact = std::numbers::pi * (ri * ri * cone / 3 + ri * ri * pick.insert_length +
                                             shoulder * (ri * ri + ri * rs + rs * rs) / 3 +
                                             rs * rs * (pick.shank_length - shoulder));
  EXPECT_NEAR(m.volume() / v_exact, 1.0, 0.03);
  DiscShape disc;
  const TriangleMesh d = make_disc(disc);
  EXPECT_EQ(d.closedness_problem(), "");
  const double R = 0.5 * disc.diameter;
  EXPECT_GT(d.volume(), std::numbers::pi * R * R * disc.tip_width);
  EXPECT_LT(d.volume(), std::numbers::pi * R * R * disc.hub_width);
  // Reaches the rim at the tip: the farthest vertex from the axle is at R.
  double r_max = 0;
  for (const auto& v : d.vertices) r_max = std::max(r_max, std::hypot(v.x(), v.z()));
  EXPECT_NEAR(r_max, R, 1e-12);
  PickShape bad = pick;
  bad.cone_angle = 5.0;
  EXPECT_THROW(make_pick(bad), std::invalid_argument);
}

TEST(ToolStl, BinaryAndAsciiRoundTripAndBadFilesAreRejected) {
  const auto dir = ts::scratch("stl");
  const TriangleMesh pick = make_pick(PickShape{});
  rockdem::io::write_stl((dir / "pick.stl").string(), pick, 1e-3);
  const TriangleMesh back = rockdem::io::read_stl((dir / "pick.stl").string(), 1e-3);
  EXPECT_EQ(back.facets.size(), pick.facets.size());
  EXPECT_EQ(back.vertices.size(), pick.vertices.size());
  EXPECT_NEAR(back.volume() / pick.volume(), 1.0, 1e-5);
  // ASCII cube in mm, with its facets all facing in: reoriented.
  std::string ascii = "solid cube\n";
  const TriangleMesh c = cube(1.0);
  for (const auto& t : c.facets) {
    ascii += " facet normal 0 0 0\n  outer loop\n";
    for (int k : {t[0], t[2], t[1]})
      ascii += "   vertex " + std::to_string(c.vertices[k].x()) + " " +
               std::to_string(c.vertices[k].y()) + " " + std::to_string(c.vertices[k].z()) + "\n";
    ascii += "  endloop\n endfacet\n";
  }
  ts::write_text(dir / "cube.stl", ascii + "endsolid cube\n");
  const TriangleMesh cube_back = rockdem::io::read_stl((dir / "cube.stl").string(), 1e-3);
  EXPECT_NEAR(cube_back.volume(), 1e-9, 1e-15);
  auto message = [&](const std::string& name, const std::string& text) {
    ts::write_text(dir / name, text);
    try {
      rockdem::io::read_stl((dir / name).string(), 1e-3);
    } catch (const rockdem::io::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Open: one facet missing.
  const auto cut = ascii.find(" facet", ascii.find("endfacet"));
  std::string open = ascii;
  open.erase(ascii.find(" facet"), cut - ascii.find(" facet"));
  EXPECT_NE(message("open.stl", open + "endsolid\n").find("open (a hole)"), std::string::npos);
  EXPECT_NE(message("truncated.stl", ascii.substr(0, ascii.size() / 2)).find("truncated"),
            std::string::npos);
  EXPECT_NE(message("inf.stl", "solid x\n facet normal 0 0 0\n outer loop\n vertex 1 inf 2\n")
                .find("not a finite number"),
            std::string::npos);
  EXPECT_NE(message("word.stl", "solid x\n facet normal 0 0 0\n outer loop\n vertex 1 a 2\n")
                .find("'a' is not a number"),
            std::string::npos);
  EXPECT_NE(message("empty.stl", "").find("empty"), std::string::npos);
  std::string binary(84 + 50 * 3, '\0');
  const std::uint32_t count = 12;  // claims 12 facets, holds 3
  std::memcpy(binary.data() + 80, &count, 4);
  EXPECT_NE(message("short.stl", binary).find("does not match"), std::string::npos);
}
