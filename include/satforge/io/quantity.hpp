#pragma once
/// @file quantity.hpp  Physical quantities written as text with a unit ("400 km", "98 deg",
/// "7.67 km/s", "3.986004415e14 m^3/s^2"), checked against the dimension a key expects and
/// converted to SI (m, kg, s, rad, A, K and their products).
///
/// Text form: a decimal number (`[+-]digits[.digits][e[+-]digits]`, also `.5`), optionally
/// followed by spaces and a unit expression. A unit expression is a product of unit symbols
/// separated by spaces or `*`, each optionally raised to an integer power with `^`
/// (`A m^2`, `N*m`, `m s^-1`); one `/` puts every factor after it in the denominator
/// (`m^3/s^2`, `km/s`). The symbols are listed in cases/README.md ("Units"). Angles are a
/// dimension of their own, so "1 rad" is not a dimensionless number and "2 deg" is not a length.
#include <string>
#include <string_view>

namespace satforge {

/// The physical dimensions that case-file keys expect.
enum class dimension {
  dimensionless,            ///< a pure number [-]
  length,                   ///< [m]
  mass,                     ///< [kg]
  time,                     ///< [s]
  angle,                    ///< [rad]
  velocity,                 ///< [m/s]
  acceleration,             ///< [m/s^2]
  area,                     ///< [m^2]
  force,                    ///< [N]
  torque,                   ///< [N m]
  momentum,                 ///< angular momentum [N m s]
  dipole,                   ///< magnetic dipole moment [A m^2]
  magnetic_field,           ///< magnetic flux density [T]
  gravitational_parameter,  ///< GM [m^3/s^2]
  power,                    ///< [W]
  temperature,              ///< [K]
  angular_rate,             ///< [rad/s]
  pressure,                 ///< [N/m^2]
  irradiance,               ///< power per area [W/m^2]
};

/// Name of a dimension with its article, as used in messages: "a length", "an angle", ...
std::string_view describe(dimension dim);

/// A typical value of the dimension with a unit, for messages: "400 km", "98 deg", ...
std::string_view example(dimension dim);

/// The SI unit of a dimension: "m", "kg", "s", "rad", "m/s", ..., "" for dimensionless.
std::string_view si_unit(dimension dim);

/// SI value of one `unit` (a unit expression as in the file comment, e.g. "km/s" -> 1000).
/// Throws invalid_input if the expression is malformed, uses an unknown symbol (with a
/// "did you mean" suggestion) or is not of dimension `expected`.
double unit_factor(std::string_view unit, dimension expected);

/// Parses `text` ("400 km", "0.017 A m^2", "0.001") as a quantity of dimension `expected` and
/// returns its value in SI units. A plain number is taken in `default_unit` (which must be of
/// dimension `expected`); with an empty `default_unit` a plain number is accepted only for
/// dimensionless quantities. The result is finite.
/// Throws invalid_input with a message of the form
/// "value '400 kg' has the wrong dimension (mass): expected a length, e.g. 400 km".
double parse_quantity(std::string_view text, dimension expected, std::string_view default_unit = {});

}  // namespace satforge
