#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <thread>
#include <vector>

#include "calibrate/packing.hpp"
#include "calibrate/specimen.hpp"
#include "io/errors.hpp"
#include "kernel/neighbor_list.hpp"
#include "test_helpers.hpp"

using namespace rockdem;
using namespace rockdem::calibrate;

namespace {
Container cylinder(double d) {
  Container c;
  c.shape = Shape::kCylinder;
  c.diameter = d;
  c.height = 2 * d;
  return c;
}
Container prism(double width, double height) {
  Container c;
  c.shape = Shape::kPrism;
  c.width = width;
  c.height = height;
  return c;
}
}  // namespace

TEST(Packing, RandomCylinderIsDenseAndIsotropic) {
  RandomPackingOptions o;
  PackingReport report;
  const Packing p = generate_random_packing(cylinder(20.0), o, &report);
  EXPECT_GT(p.size(), 1500u);
  EXPECT_GT(report.porosity, 0.36);  // walls loosen a small specimen a little
  EXPECT_LT(report.porosity, 0.42);
  EXPECT_LT(report.max_overlap, 0.05);
  const double r_min = 2.0 / 2.5, r_max = 1.5 * r_min;
  for (double r : p.radius) {
    EXPECT_GE(r, r_min - 1e-12);
    EXPECT_LE(r, r_max + 1e-12);
  }
  // Fabric tensor of near-contact normals: isotropic packings give eigenvalues near 1/3.
  Eigen::Matrix3d fabric = Eigen::Matrix3d::Zero();
  int n = 0;
  for (auto [i, j] : kernel::close_pairs(p.position, p.radius, 0.05)) {
    const Vec3 d = (p.position[j] - p.position[i]).normalized();
    fabric += d * d.transpose();
    ++n;
  }
  fabric /= n;
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(fabric).eigenvalues();
  EXPECT_GT(ev.minCoeff(), 0.28);
  EXPECT_LT(ev.maxCoeff(), 0.39);
  for (const auto& x : p.position) EXPECT_LE(std::hypot(x[0], x[1]), 10.0);
}

TEST(Packing, SeededAndReproducible) {
  RandomPackingOptions o;
  const Packing a = generate_random_packing(cylinder(10.0), o, nullptr);
  const Packing b = generate_random_packing(cylinder(10.0), o, nullptr);
  o.seed = 2;
  const Packing c = generate_random_packing(cylinder(10.0), o, nullptr);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.position[i], b.position[i]);
  EXPECT_NE(a.position[0], c.position[0]);
}

TEST(Packing, CacheReusesAndScales) {
  const auto dir = ts::scratch("cache");
  setenv("ROCKDEM_CACHE", dir.c_str(), 1);
  RandomPackingOptions o;
  PackingReport first, second;
  const Packing a = cached_random_packing(cylinder(12.0), o, &first);
  const Packing b = cached_random_packing(cylinder(12.0), o, &second);
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(second.from_cache);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.position[i], b.position[i]);
  // The same dimensionless packing serves any radius.
  SpecimenConfig s;
  s.container = cylinder(12e-3);
  s.radius = 1e-3;
  const Specimen big = build_specimen(s, "<test>");
  s.container = cylinder(6e-3);
  s.radius = 0.5e-3;
  const Specimen small = build_specimen(s, "<test>");
  EXPECT_TRUE(small.report.from_cache);
  ASSERT_EQ(big.packing.size(), small.packing.size());
  EXPECT_NEAR(big.packing.radius[7], 2.0 * small.packing.radius[7], 1e-15);
}

// A calibration batch asks for one packing from several threads at once (one seed, several
// points): it is generated once, every caller gets it, and no temporary file is left.
TEST(Packing, ConcurrentRequestsForOnePackingGenerateItOnce) {
  const auto dir = ts::scratch("cache-concurrent");
  setenv("ROCKDEM_CACHE", dir.c_str(), 1);
  RandomPackingOptions o;
  constexpr int kCallers = 4;
  std::vector<Packing> got(kCallers);
  std::vector<PackingReport> reports(kCallers);
  std::vector<std::thread> callers;
  for (int k = 0; k < kCallers; ++k)
    callers.emplace_back(
        [&, k] { got[k] = cached_random_packing(cylinder(10.0), o, &reports[k]); });
  for (auto& t : callers) t.join();
  int generated = 0;
  for (int k = 0; k < kCallers; ++k) {
    generated += reports[k].from_cache ? 0 : 1;
    ASSERT_EQ(got[k].size(), got[0].size());
    for (std::size_t i = 0; i < got[0].size(); ++i)
      EXPECT_EQ(got[k].position[i], got[0].position[i]);
  }
  EXPECT_EQ(generated, 1);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 1);
}

TEST(Packing, DamagedCacheFilesAreRegeneratedNotTrusted) {
  const auto dir = ts::scratch("cache-damaged");
  setenv("ROCKDEM_CACHE", dir.c_str(), 1);
  RandomPackingOptions o;
  PackingReport report;
  const Packing original = cached_random_packing(cylinder(10.0), o, &report);
  const std::string file = report.cache_file;
  const auto bytes = std::filesystem::file_size(file);
  std::string key;
  {
    H5::H5File f(file, H5F_ACC_RDONLY);
    H5::Attribute a = f.openAttribute("key");
    a.read(a.getStrType(), key);
  }
  auto regenerated = [&] {
    PackingReport r;
    const Packing p = cached_random_packing(cylinder(10.0), o, &r);
    EXPECT_FALSE(r.from_cache);
    EXPECT_EQ(p.position, original.position);
  };
  std::filesystem::resize_file(file, bytes / 2);  // a torn file
  regenerated();
  {  // the right key over inconsistent arrays: more radii than positions
    H5::H5File f(file, H5F_ACC_TRUNC);
    H5::StrType type(H5::PredType::C_S1, key.size() + 1);
    f.createAttribute("key", type, H5::DataSpace(H5S_SCALAR)).write(type, key.c_str());
    const hsize_t three[1] = {3}, dims[2] = {2, 3}, n[1] = {1000};
    const double stats[3] = {0, 0, 0};
    f.createAttribute("stats", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, three))
        .write(H5::PredType::NATIVE_DOUBLE, stats);
    const std::vector<double> xyz(6, 0.5), r(1000, 1.0);
    f.createDataSet("position", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, dims))
        .write(xyz.data(), H5::PredType::NATIVE_DOUBLE);
    f.createDataSet("radius", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, n))
        .write(r.data(), H5::PredType::NATIVE_DOUBLE);
  }
  regenerated();
}

TEST(Packing, SimpleCubicFillsThePrism) {
  Container fitted;
  const Packing p = generate_simple_cubic(prism(10.0, 21.0), 1.0, &fitted);
  EXPECT_EQ(p.size(), 5u * 5u * 10u);
  EXPECT_DOUBLE_EQ(fitted.height, 20.0);
}

// Each sphere of an n x n x n simple-cubic lattice touches its 6 axial neighbours, less those
// missing at the faces: 6 (n - 1) / n per sphere over the lattice; the diagonal ones are
// 2 (sqrt 2 - 1) r away, beyond the coordination gap. The (n - 4)^3 spheres at least 5 radii
// from every face have all six.
TEST(Packing, CoordinationOfASimpleCubicLatticeIsSixInTheBulk) {
  Container fitted;
  const Packing p = generate_simple_cubic(prism(20.0, 20.0), 1.0, &fitted);
  ASSERT_EQ(p.size(), 1000u);
  PackingReport report;
  measure_packing(p, fitted, 1.0, &report);
  EXPECT_NEAR(report.coordination, 6.0 * 9.0 / 10.0, 1e-12);
  EXPECT_EQ(report.bulk_spheres, 6 * 6 * 6);
  EXPECT_NEAR(report.bulk_coordination, 6.0, 1e-12);
}

TEST(Packing, WallDistanceOfEachShape) {
  Container cyl = cylinder(10.0);  // radius 5, height 20
  EXPECT_DOUBLE_EQ(cyl.wall_distance(Vec3(0, 0, 10)), 5.0);
  EXPECT_DOUBLE_EQ(cyl.wall_distance(Vec3(3, 0, 10)), 2.0);
  EXPECT_DOUBLE_EQ(cyl.wall_distance(Vec3(0, 0, 1.5)), 1.5);
  Container disc = cyl;
  disc.shape = Shape::kDisc;
  disc.flat_angle = 2.0 * std::acos(0.6);  // flats at |y| = 3
  EXPECT_NEAR(disc.wall_distance(Vec3(0, 2, 10)), 1.0, 1e-12);
  EXPECT_NEAR(disc.wall_distance(Vec3(4, 0, 10)), 1.0, 1e-12);
  Container box;
  box.shape = Shape::kBox;
  box.width = 8.0;
  box.thickness = 4.0;
  box.height = 30.0;
  EXPECT_DOUBLE_EQ(box.wall_distance(Vec3(0, 0, 15)), 2.0);
  EXPECT_DOUBLE_EQ(box.wall_distance(Vec3(3.5, 0, 15)), 0.5);
  EXPECT_LT(box.wall_distance(Vec3(0, 3, 15)), 0.0);
}

// The layers next to a wall are looser than the bulk, which the bulk measure leaves out.
TEST(Packing, RandomPackingsBulkIsBetterConnectedThanItsWallLayers) {
  RandomPackingOptions o;
  o.seed = 3;
  const Container c = cylinder(28.0);
  PackingReport report;
  const Packing p = generate_random_packing(c, o, &report);
  EXPECT_GT(report.bulk_spheres, 1000);
  EXPECT_GT(report.bulk_coordination, report.coordination + 0.3);
  EXPECT_GT(report.coordination, 5.0);
  EXPECT_LT(report.bulk_coordination, 10.0);
}

TEST(Packing, ImportsYadeTextExport) {
  const auto dir = ts::scratch("import");
  ts::write_text(dir / "pack.txt",
                 "# x y z r clump\n"
                 "0.0 0.0 0.0 0.001 -1\n"
                 "0.002 0.0 0.0 0.001 -1\n"
                 "\n"
                 "0.001 0.0 0.0017 0.001 3\n");
  SpecimenConfig s;
  s.packing = PackingKind::kFile;
  s.file = (dir / "pack.txt").string();
  s.container.shape = Shape::kPrism;
  const Specimen spec = build_specimen(s, "<test>");
  ASSERT_EQ(spec.packing.size(), 3u);
  EXPECT_NEAR(spec.container.height, 0.0037, 1e-12);  // platens at the extremes
  double lowest = 1.0;
  for (std::size_t i = 0; i < 3; ++i)
    lowest = std::min(lowest, spec.packing.position[i][2] - 0.001);
  EXPECT_NEAR(lowest, 0.0, 1e-15);
}

TEST(Packing, BadPackingFilesNameTheLine) {
  const auto dir = ts::scratch("badpack");
  ts::write_text(dir / "bad.txt", "0 0 0 0.001\n0 0 x 0.001\n");
  try {
    read_packing_text((dir / "bad.txt").string());
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  ts::write_text(dir / "short.txt", "0 0 0.001\n");
  EXPECT_THROW(read_packing_text((dir / "short.txt").string()), io::InputError);
  ts::write_text(dir / "neg.txt", "0 0 0 -1\n1 1 1 1\n");
  EXPECT_THROW(read_packing_text((dir / "neg.txt").string()), io::InputError);
  EXPECT_THROW(read_packing_text((dir / "missing.txt").string()), io::InputError);
}

TEST(Packing, MortonOrderInterleavesCellBitsAndKeepsEverySphere) {
  EXPECT_EQ(morton_code(1, 0, 0), 1u);
  EXPECT_EQ(morton_code(0, 1, 0), 2u);
  EXPECT_EQ(morton_code(0, 0, 1), 4u);
  EXPECT_EQ(morton_code(3, 3, 3), 63u);
  EXPECT_EQ(morton_code(5, 0, 0), 0b1000001u);
  EXPECT_EQ(morton_code(1u << 20, 0, 0), 1ull << 60);
  // A 4 x 4 x 4 grid of spheres in cells of 2 r_max, stored in reverse: the Z-curve visits
  // each 2 x 2 x 2 block of cells before the next, so the first eight are the corner block.
  Packing p;
  for (int k = 3; k >= 0; --k)
    for (int j = 3; j >= 0; --j)
      for (int i = 3; i >= 0; --i) {
        p.position.push_back(Vec3(i + 0.5, j + 0.5, k + 0.5) * 2e-3);
        p.radius.push_back(1e-3);
      }
  Packing sorted = p;
  sort_morton(sorted);
  ASSERT_EQ(sorted.size(), p.size());
  for (std::size_t n = 0; n < 8; ++n) EXPECT_LT(sorted.position[n].maxCoeff(), 4e-3) << n;
  EXPECT_TRUE(sorted.position[0].isApprox(Vec3(1e-3, 1e-3, 1e-3)));
  EXPECT_TRUE(sorted.position[1].isApprox(Vec3(3e-3, 1e-3, 1e-3)));
  EXPECT_TRUE(sorted.position[2].isApprox(Vec3(1e-3, 3e-3, 1e-3)));
  double sum_before = 0, sum_after = 0;
  for (std::size_t n = 0; n < p.size(); ++n) {
    sum_before += p.position[n].x() + 10 * p.position[n].y() + 100 * p.position[n].z();
    sum_after +=
        sorted.position[n].x() + 10 * sorted.position[n].y() + 100 * sorted.position[n].z();
  }
  EXPECT_NEAR(sum_after, sum_before, 1e-12);
}

// A far-flung or non-finite sphere coarsens the grid instead of overflowing its cell counts
// (converting those to int was undefined behaviour); the close pairs stay exact.
TEST(CellGrid, FarOrNonFiniteSpheresKeepTheClosePairsExact) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using kernel::Vec3;
  // The last set's extent overflows to infinity (1e308 - (-1e308)).
  const std::vector<std::vector<Vec3>> strays{
      {{1e300, 0, 0}}, {{-1e308, 1e308, 0}}, {{nan, 0, 0}}, {{1e308, 0, 0}, {-1e308, 0, 0}}};
  for (const auto& far : strays) {
    std::vector<Vec3> position{{0, 0, 0}, {1.9, 0, 0}};
    position.insert(position.end(), far.begin(), far.end());
    const std::vector<double> radius(position.size(), 1.0);
    const auto pairs = kernel::close_pairs(position, radius, 0.0);
    ASSERT_EQ(pairs.size(), 1u) << far.front().transpose();
    EXPECT_EQ(pairs[0], std::make_pair(0, 1));
  }
}

// The search runs on the threads in ranges of first spheres; joined in order, each range
// sorted, they must be every pair within reach, once, sorted, for any number of threads.
TEST(CellGrid, ClosePairsOnThreadsAreTheBruteForcePairs) {
  using kernel::Vec3;
  const int n = 6000;  // above the size searched on one thread
  std::vector<Vec3> position;
  std::vector<double> radius;
  std::uint64_t state = 3;
  auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (int a = 0; a < n; ++a) {
    position.emplace_back(0.15 * uniform(), 0.15 * uniform(), 0.15 * uniform());
    radius.push_back(2e-3 * (1.0 + uniform()));
  }
  const double margin = 1e-3;
  std::vector<std::pair<int, int>> expected;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double reach = radius[i] + radius[j] + margin;
      if ((position[j] - position[i]).squaredNorm() < reach * reach) expected.emplace_back(i, j);
    }
  ASSERT_GT(expected.size(), 5000u);
  const int threads = omp_get_max_threads();
  for (const int t : {1, 2, 3, 7}) {
    omp_set_num_threads(t);
    EXPECT_EQ(kernel::close_pairs(position, radius, margin), expected) << t << " threads";
  }
  // Below the default threshold, threshold 0 puts the search on the threads anyway: 600
  // spheres on 7 threads, and 3 spheres, more threads than spheres (empty ranges).
  ASSERT_LT(600, kernel::kDefaultParallelThreshold);
  for (const std::size_t few : {std::size_t{3}, std::size_t{600}}) {
    const std::span<const Vec3> x(position.data(), few);
    const std::span<const double> r(radius.data(), few);
    std::vector<std::pair<int, int>> within;
    for (auto [i, j] : expected)
      if (static_cast<std::size_t>(j) < few) within.emplace_back(i, j);
    if (few > 3) {
      EXPECT_GT(within.size(), 10u);
    }
    EXPECT_EQ(kernel::close_pairs(x, r, margin, 0), within) << few << " spheres";
  }
  omp_set_num_threads(threads);
}

TEST(CellGrid, ACellSizeThatIsNotPositiveIsAnError) {
  const std::vector<kernel::Vec3> position{{0, 0, 0}};
  EXPECT_THROW(kernel::CellGrid(position, 0.0), std::invalid_argument);
  EXPECT_THROW(kernel::CellGrid(position, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  EXPECT_NO_THROW(kernel::CellGrid(std::vector<kernel::Vec3>{}, 0.0));  // nothing to bin
}
