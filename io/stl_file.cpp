#include "io/stl_file.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"

namespace rockdem::io {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw InputError(path + ": " + message);
}

void add_corner(kernel::TriangleMesh& m, const kernel::Vec3& x, const std::string& where) {
  if (!x.allFinite()) throw InputError(where + ": vertex coordinate is not a finite number");
  m.vertices.push_back(x);
}

kernel::TriangleMesh read_binary(const std::string& path, const std::string& bytes, double scale) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  kernel::TriangleMesh m;
  for (std::uint32_t f = 0; f < count; ++f) {
    const char* record = bytes.data() + 84 + 50 * static_cast<std::size_t>(f);
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, record + 12 + 12 * c, 12);
      add_corner(m, scale * kernel::Vec3(xyz[0], xyz[1], xyz[2]),
                 path + ": binary facet " + std::to_string(f));
    }
    const int v = static_cast<int>(3 * f);
    m.facets.push_back({v, v + 1, v + 2});
  }
  return m;
}

kernel::TriangleMesh read_ascii(const std::string& path, const std::string& text, double scale) {
  kernel::TriangleMesh m;
  std::istringstream in(text);
  std::string line;
  int line_number = 0, corners = 0;
  bool ended = false;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream words(line);
    std::string word;
    if (!(words >> word)) continue;
    const std::string where = path + ":" + std::to_string(line_number);
    if (word == "vertex") {
      double xyz[3];
      for (double& x : xyz) {
        std::string token;
        if (!(words >> token)) throw InputError(where + ": 'vertex' needs three numbers");
        char* end = nullptr;
        x = std::strtod(token.c_str(), &end);
        if (end == token.c_str() || *end != '\0')
          throw InputError(where + ": '" + token + "' is not a number");
      }
      add_corner(m, scale * kernel::Vec3(xyz[0], xyz[1], xyz[2]), where);
      ++corners;
    } else if (word == "endloop") {
      if (corners != 3)
        throw InputError(where + ": a facet has " + std::to_string(corners) +
                         " vertices; STL facets are triangles");
      const int v = static_cast<int>(m.vertices.size()) - 3;
      m.facets.push_back({v, v + 1, v + 2});
      corners = 0;
    } else if (word == "endsolid") {
      ended = true;
      break;
    } else if (word != "solid" && word != "facet" && word != "outer" && word != "endfacet") {
      throw InputError(where + ": unexpected '" + word + "' in an ASCII STL");
    }
  }
  if (corners != 0 || !ended)
    fail(path, "truncated ASCII STL (no 'endsolid' after the last facet)");
  return m;
}

}  // namespace

kernel::TriangleMesh read_stl(const std::string& path, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) fail(path, "scale must be a finite number > 0");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the STL file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_stl(bytes, path, scale);
}

kernel::TriangleMesh parse_stl(const std::string& bytes, const std::string& path, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) fail(path, "scale must be a finite number > 0");
  if (bytes.empty()) fail(path, "the STL file is empty");
  kernel::TriangleMesh m;
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);
  const bool binary = bytes.size() >= 84 && bytes.size() == 84 + 50 * std::size_t{count};
  if (binary)
    m = read_binary(path, bytes, scale);
  else if (bytes.compare(0, 5, "solid") == 0)
    m = read_ascii(path, bytes, scale);
  else if (bytes.size() >= 84)
    fail(path, "binary STL of " + std::to_string(bytes.size()) + " bytes does not match its " +
                   std::to_string(count) + " facets (" +
                   std::to_string(84 + 50 * std::size_t{count}) +
                   " bytes expected): truncated or not an STL file");
  else
    fail(path, "neither an ASCII STL (starting with 'solid') nor a binary one (too short)");
  if (m.facets.empty()) fail(path, "the STL file has no facets");
  double extent = 0.0;
  for (const auto& v : m.vertices) extent = std::max(extent, v.cwiseAbs().maxCoeff());
  m.merge_vertices(1e-9 * std::max(extent, 1e-30));
  if (m.volume() < 0.0)
    for (auto& t : m.facets) std::swap(t[1], t[2]);
  if (const std::string problem = m.closedness_problem(); !problem.empty())
    fail(path, "not a closed tool surface: " + problem);
  return m;
}

void write_stl(const std::string& path, const kernel::TriangleMesh& mesh, double scale) {
  std::string bytes = "rockdem tool, binary STL";
  bytes.resize(80, ' ');
  const auto count = static_cast<std::uint32_t>(mesh.facets.size());
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (std::size_t f = 0; f < mesh.facets.size(); ++f) {
    float record[12];
    const kernel::Vec3 n = mesh.facet_normal(f);
    for (int d = 0; d < 3; ++d) record[d] = static_cast<float>(n[d]);
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        record[3 + 3 * c + d] = static_cast<float>(mesh.vertices[mesh.facets[f][c]][d] / scale);
    bytes.append(reinterpret_cast<const char*>(record), sizeof record);
    bytes.append(2, '\0');
  }
  write_file_atomically(path, bytes);
}

}  // namespace rockdem::io
