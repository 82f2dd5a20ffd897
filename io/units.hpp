#pragma once
// Quantities with units in input files: "18.69 GPa", "0.5 mm", "5.4e6 N/m", "2650 kg/m^3".
// Everything is converted to SI; a unit of the wrong dimension is an error.
#include <string>

namespace rockdem::io {

/// Exponents of metre, kilogram and second.
struct Dimension {
  int length = 0, mass = 0, time = 0;
  bool operator==(const Dimension&) const = default;
};

namespace dim {
inline constexpr Dimension kNone{0, 0, 0};
inline constexpr Dimension kLength{1, 0, 0};
inline constexpr Dimension kTime{0, 0, 1};
inline constexpr Dimension kRate{0, 0, -1};
inline constexpr Dimension kVelocity{1, 0, -1};
inline constexpr Dimension kForce{1, 1, -2};
inline constexpr Dimension kStiffness{0, 1, -2};  // N/m
inline constexpr Dimension kPressure{-1, 1, -2};
inline constexpr Dimension kDensity{-3, 1, 0};
inline constexpr Dimension kEnergy{2, 1, -2};
inline constexpr Dimension kMass{0, 1, 0};
}  // namespace dim

/// A readable name for a dimension ("force (N)", "length (m)", or "m^a kg^b s^c").
std::string dimension_name(Dimension d);

struct Quantity {
  double value;  ///< in SI
  Dimension dim;
};

/// Parses "<number> [unit]"; throws std::invalid_argument with a message fit for a user.
Quantity parse_quantity(const std::string& text);

/// Parses and checks the dimension; a bare number is taken as SI.
double parse_quantity_as(const std::string& text, Dimension expected);

}  // namespace rockdem::io
