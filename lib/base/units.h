// Physical quantities given as text: "0.75 mm", "25 mm/min", "1.0367e10 N/m^3", "24 MPa".
//
// A quantity is a number followed by an optional unit expression. The expression is a product
// of unit symbols, each with an optional integer power (`m^3`, `s^-1`), joined by `*`, `.` or
// `/` (everything after a `/` is in the denominator, as in `N/m^3` or `kg/m^3`). The value is
// converted to SI; its dimension is the exponent vector over mass, length, time and angle.
// Angles are kept as their own dimension so that "30 mm" cannot be given for an edge angle.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace stalk::base {

/// Exponents of mass (kg), length (m), time (s) and plane angle (rad).
struct Dimension {
  std::array<int, 4> exponent{0, 0, 0, 0};

  static constexpr Dimension of(int mass, int length, int time, int angle = 0) {
    Dimension d;
    d.exponent = {mass, length, time, angle};
    return d;
  }
  bool operator==(const Dimension&) const = default;
  bool is_none() const { return *this == Dimension{}; }
};

namespace dim {
inline constexpr Dimension none{};
inline constexpr Dimension length = Dimension::of(0, 1, 0);
inline constexpr Dimension mass = Dimension::of(1, 0, 0);
inline constexpr Dimension time = Dimension::of(0, 0, 1);
inline constexpr Dimension angle = Dimension::of(0, 0, 0, 1);
inline constexpr Dimension velocity = Dimension::of(0, 1, -1);
inline constexpr Dimension acceleration = Dimension::of(0, 1, -2);
inline constexpr Dimension angular_velocity = Dimension::of(0, 0, -1, 1);
inline constexpr Dimension force = Dimension::of(1, 1, -2);
inline constexpr Dimension pressure = Dimension::of(1, -1, -2);
inline constexpr Dimension density = Dimension::of(1, -3, 0);
/// Bond stiffness per unit area (N/m^3), as EDEM's Bonding V2 states it.
inline constexpr Dimension stiffness_per_area = Dimension::of(1, -2, -2);
}  // namespace dim

/// SI symbol of a dimension ("m", "N/m^3", "Pa", ...); used in messages and generated docs.
std::string si_symbol(const Dimension& d);

struct Quantity {
  double value = 0.0;  ///< in SI
  Dimension dimension;
};

/// Parses "number [unit]". Throws std::invalid_argument with a readable reason on failure.
Quantity parse_quantity(std::string_view text);

/// Parses a plain number (the whole text, no unit). Returns false when the text is not one.
bool parse_number(std::string_view text, double& value);

}  // namespace stalk::base
