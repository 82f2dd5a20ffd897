#include "io/units.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rockdem::io {
namespace {

struct Unit {
  double factor;
  Dimension dim;
};

const std::map<std::string, Unit>& base_units() {
  static const std::map<std::string, Unit> units = {
      {"m", {1.0, dim::kLength}},     {"g", {1e-3, dim::kMass}},
      {"s", {1.0, dim::kTime}},       {"N", {1.0, dim::kForce}},
      {"Pa", {1.0, dim::kPressure}},  {"J", {1.0, dim::kEnergy}},
      {"Hz", {1.0, dim::kRate}},      {"t", {1e3, dim::kMass}},
      {"min", {60.0, dim::kTime}},    {"h", {3600.0, dim::kTime}},
      {"in", {0.0254, dim::kLength}}, {"rpm", {1.0 / 60.0, dim::kRate}},
      {"%", {0.01, dim::kNone}},      {"1", {1.0, dim::kNone}},
      {"rad", {1.0, dim::kNone}},     {"deg", {M_PI / 180.0, dim::kNone}},
  };
  return units;
}

const std::map<std::string, double>& prefixes() {
  static const std::map<std::string, double> p = {{"G", 1e9},  {"M", 1e6},  {"k", 1e3},
                                                  {"c", 1e-2}, {"m", 1e-3}, {"u", 1e-6},
                                                  {"µ", 1e-6}, {"n", 1e-9}};
  return p;
}

Unit lookup(const std::string& token) {
  const auto& units = base_units();
  if (auto it = units.find(token); it != units.end()) return it->second;
  for (const auto& [prefix, factor] : prefixes()) {
    if (token.size() <= prefix.size() || token.compare(0, prefix.size(), prefix) != 0) continue;
    if (auto it = units.find(token.substr(prefix.size())); it != units.end())
      if (it->second.dim != dim::kNone || it->first == "rad")
        return {factor * it->second.factor, it->second.dim};
  }
  throw std::invalid_argument("unknown unit '" + token + "'");
}

Dimension scaled(Dimension d, int power) {
  return {d.length * power, d.mass * power, d.time * power};
}

Dimension add(Dimension a, Dimension b) {
  return {a.length + b.length, a.mass + b.mass, a.time + b.time};
}

constexpr long kMaxExponent = 12;

// Parses "kg/m^3", "N/m", "1/s", "N*m", "m/s^2": each '/' divides by the next factor only.
Unit parse_unit(const std::string& text) {
  Unit total{1.0, dim::kNone};
  std::size_t pos = 0;
  int sign = 1;
  while (pos < text.size()) {
    std::size_t end = text.find_first_of("*/", pos);
    std::string factor = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    while (!factor.empty() && std::isspace(static_cast<unsigned char>(factor.back())))
      factor.pop_back();
    while (!factor.empty() && std::isspace(static_cast<unsigned char>(factor.front())))
      factor.erase(0, 1);
    if (factor.empty()) throw std::invalid_argument("malformed unit '" + text + "'");
    int power = 1;
    if (auto caret = factor.find('^'); caret != std::string::npos) {
      const std::string exponent = factor.substr(caret + 1);
      char* rest = nullptr;
      const long value = std::strtol(exponent.c_str(), &rest, 10);
      if (exponent.empty() || *rest != '\0')
        throw std::invalid_argument("malformed exponent in unit '" + text + "'");
      // No physical unit needs more; larger exponents would overflow the dimension counts.
      if (value < -kMaxExponent || value > kMaxExponent)
        throw std::invalid_argument("exponent in unit '" + text + "' is outside [-" +
                                    std::to_string(kMaxExponent) + ", " +
                                    std::to_string(kMaxExponent) + "]");
      power = static_cast<int>(value);
      factor = factor.substr(0, caret);
    }
    const Unit u = lookup(factor);
    total.factor *= std::pow(u.factor, sign * power);
    total.dim = add(total.dim, scaled(u.dim, sign * power));
    if (end == std::string::npos) break;
    sign = text[end] == '/' ? -1 : 1;
    pos = end + 1;
  }
  return total;
}

}  // namespace

std::string dimension_name(Dimension d) {
  static const std::map<std::string, Dimension> named = {{"dimensionless", dim::kNone},
                                                         {"length (m)", dim::kLength},
                                                         {"time (s)", dim::kTime},
                                                         {"rate (1/s)", dim::kRate},
                                                         {"velocity (m/s)", dim::kVelocity},
                                                         {"force (N)", dim::kForce},
                                                         {"stiffness (N/m)", dim::kStiffness},
                                                         {"pressure (Pa)", dim::kPressure},
                                                         {"density (kg/m^3)", dim::kDensity},
                                                         {"energy (J)", dim::kEnergy},
                                                         {"mass (kg)", dim::kMass}};
  for (const auto& [name, value] : named)
    if (value == d) return name;
  std::ostringstream s;
  s << "m^" << d.length << " kg^" << d.mass << " s^" << d.time;
  return s.str();
}

Quantity parse_quantity(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double number = std::strtod(begin, &end);
  if (end == begin) throw std::invalid_argument("'" + text + "' is not a number");
  if (!std::isfinite(number)) throw std::invalid_argument("'" + text + "' is not a finite number");
  std::string rest(end);
  while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.front()))) rest.erase(0, 1);
  while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.back()))) rest.pop_back();
  if (rest.empty()) return {number, dim::kNone};
  const Unit u = parse_unit(rest);
  return {number * u.factor, u.dim};
}

double parse_quantity_as(const std::string& text, Dimension expected) {
  const Quantity q = parse_quantity(text);
  const bool bare = text.find_first_not_of("0123456789+-.eE \t") == std::string::npos;
  if (bare) return q.value;
  if (q.dim != expected)
    throw std::invalid_argument("'" + text + "' is a " + dimension_name(q.dim) + ", expected a " +
                                dimension_name(expected));
  return q.value;
}

}  // namespace rockdem::io
