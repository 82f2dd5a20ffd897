#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calibrate/packing.hpp"
#include "io/errors.hpp"

namespace rockdem::calibrate {

Packing read_packing_text(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw io::InputError(path + ": packing file not found");
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (!in && !in.eof()) throw io::InputError(path + ": cannot read the packing file");
  return parse_packing_text(buffer.str(), path);
}

Packing parse_packing_text(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  Packing p;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find('\0') != std::string::npos)
      throw io::InputError(path + ": line " + std::to_string(number) +
                           ": binary data where 'x y z r' text rows were expected");
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream row(line);
    double v[4];
    for (int k = 0; k < 4; ++k) {
      std::string field;
      if (!(row >> field))
        throw io::InputError(path + ": line " + std::to_string(number) +
                             ": expected 4 numbers 'x y z r' in metres, found " +
                             std::to_string(k));
      char* end = nullptr;
      v[k] = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || *end != '\0' || !std::isfinite(v[k]))
        throw io::InputError(path + ": line " + std::to_string(number) + ": '" + field +
                             "' is not a finite number");
    }
    if (v[3] <= 0.0)
      throw io::InputError(path + ": line " + std::to_string(number) + ": radius " +
                           std::to_string(v[3]) + " must be > 0 m");
    p.position.emplace_back(v[0], v[1], v[2]);
    p.radius.push_back(v[3]);
  }
  if (p.size() < 2) throw io::InputError(path + ": fewer than 2 spheres in the packing file");
  return p;
}

}  // namespace rockdem::calibrate
