#include <H5Cpp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "calibrate/packing.hpp"
#include "io/atomic_file.hpp"
#include "io/content_hash.hpp"

namespace rockdem::calibrate {
namespace {

// Bump when the generator changes, so stale packings are never reused. 2: a point's
// coordinates are drawn in a fixed order (version 1 caches written by a clang build hold
// other packings than g++ would generate, and were being reused by the fixed code).
constexpr int kGeneratorVersion = 2;

std::string cache_key(const Container& c, const RandomPackingOptions& o) {
  std::ostringstream s;
  s.precision(12);
  s << "rockdem-random-v" << kGeneratorVersion << " shape=" << shape_name(c.shape)
    << " D=" << c.diameter << " W=" << c.width << " T=" << c.thickness << " H=" << c.height
    << " flat=" << c.flat_angle << " ratio=" << o.radius_ratio << " phi=" << o.solid_fraction
    << " seed=" << o.seed << " tol=" << o.overlap_tolerance << " steps=" << o.max_sweeps;
  return s.str();
}

// A cache file is rockdem's own, not user input: one that is unreadable, from another
// generator version or inconsistent inside (a damaged disk, a killed writer of an older
// version) is reported and regenerated, never trusted.
bool load(const std::string& file, const std::string& key, Packing* p, PackingReport* report) {
  try {
    H5::Exception::dontPrint();
    H5::H5File f(file, H5F_ACC_RDONLY);
    H5::Attribute a = f.openAttribute("key");
    std::string stored;
    a.read(a.getStrType(), stored);
    if (stored != key) return false;
    H5::DataSet pos = f.openDataSet("position"), rad = f.openDataSet("radius");
    hsize_t dims[2] = {0, 0}, n[1] = {0}, three[1] = {0};
    const H5::Attribute stats_attribute = f.openAttribute("stats");
    if (pos.getSpace().getSimpleExtentNdims() != 2 || rad.getSpace().getSimpleExtentNdims() != 1 ||
        stats_attribute.getSpace().getSimpleExtentNdims() != 1)
      return false;
    pos.getSpace().getSimpleExtentDims(dims);
    rad.getSpace().getSimpleExtentDims(n);
    stats_attribute.getSpace().getSimpleExtentDims(three);
    if (dims[1] != 3 || n[0] != dims[0] || three[0] != 3 || dims[0] < 2 ||
        dims[0] * 4 * sizeof(double) > std::filesystem::file_size(file))
      return false;
    std::vector<double> flat(dims[0] * 3);
    p->radius.resize(dims[0]);
    pos.read(flat.data(), H5::PredType::NATIVE_DOUBLE);
    rad.read(p->radius.data(), H5::PredType::NATIVE_DOUBLE);
    p->position.resize(dims[0]);
    for (hsize_t i = 0; i < dims[0]; ++i) {
      p->position[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
      if (!p->position[i].allFinite() || !(p->radius[i] > 0.0) || !std::isfinite(p->radius[i]))
        return false;
    }
    double stats[3];
    stats_attribute.read(H5::PredType::NATIVE_DOUBLE, stats);
    report->porosity = stats[0];
    report->mean_overlap = stats[1];
    report->max_overlap = stats[2];
    return true;
  } catch (const H5::Exception&) {
    return false;  // unreadable or foreign file: regenerate and overwrite
  }
}

void store(const std::string& file, const std::string& key, const Packing& p,
           const PackingReport& r) {
  const std::string tmp = io::temporary_path_for(file);
  {
    H5::H5File f(tmp, H5F_ACC_TRUNC);
    H5::StrType type(H5::PredType::C_S1, key.size() + 1);
    f.createAttribute("key", type, H5::DataSpace(H5S_SCALAR)).write(type, key.c_str());
    const hsize_t three[1] = {3};
    const double stats[3] = {r.porosity, r.mean_overlap, r.max_overlap};
    f.createAttribute("stats", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, three))
        .write(H5::PredType::NATIVE_DOUBLE, stats);
    std::vector<double> flat;
    for (const auto& x : p.position) flat.insert(flat.end(), {x[0], x[1], x[2]});
    const hsize_t dims[2] = {p.size(), 3};
    f.createDataSet("position", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, dims))
        .write(flat.data(), H5::PredType::NATIVE_DOUBLE);
    const hsize_t n[1] = {p.size()};
    f.createDataSet("radius", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, n))
        .write(p.radius.data(), H5::PredType::NATIVE_DOUBLE);
  }
  io::commit_temporary(tmp, file);
}

}  // namespace

std::string packing_cache_folder() {
  if (const char* env = std::getenv("ROCKDEM_CACHE"); env && *env) return env;
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/rockdem";
  return ".rockdem-cache";
}

namespace {

// Runs asking for the same packing at once (one packing, several points of a calibration
// batch) wait for the first to generate and store it, then read it.
std::mutex& mutex_for(const std::string& key) {
  static std::mutex guard;
  static std::map<std::string, std::unique_ptr<std::mutex>> per_key;
  const std::lock_guard lock(guard);
  auto& m = per_key[key];
  if (!m) m = std::make_unique<std::mutex>();
  return *m;
}

}  // namespace

Packing cached_random_packing(const Container& c, const RandomPackingOptions& o,
                              PackingReport* report) {
  const std::string key = cache_key(c, o);
  const std::lock_guard lock(mutex_for(key));
  const std::string file = packing_cache_folder() + "/packing-" + io::fnv1a_hex(key) + ".h5";
  Packing p;
  PackingReport local;
  const bool present = std::filesystem::exists(file);
  if (present && load(file, key, &p, &local)) {
    local.from_cache = true;
  } else {
    if (present)
      std::fprintf(stderr,
                   "rockdem: warning: %s: unreadable or damaged packing cache; "
                   "regenerating it\n",
                   file.c_str());
    p = generate_random_packing(c, o, &local);
    try {
      std::filesystem::create_directories(packing_cache_folder());
      store(file, key, p, local);
    } catch (const std::exception&) {
      // A read-only cache only costs time; the packing itself is fine.
    }
  }
  local.cache_file = file;
  if (report) *report = local;
  return p;
}

}  // namespace rockdem::calibrate
