#pragma once
/// @file debris_settings.hpp  Settings of the `debris` analysis: built by the case reader (an
/// analyses: entry), by Python or by C++; checked by its analysis_entry<>::validate(). SI units.
#include <limits>
#include <vector>

namespace satforge {

/// The `debris` analysis: the NASA-91 flux at the orbit (environment/debris.hpp).
struct debris_analysis_settings {
  std::vector<double> diameters;  ///< [m] (default: 1e-3 cm to 1 m, one per decade)
  int year = 0;                   ///< 0: the case epoch's year
  /// S: 13-month smoothed F10.7 of year - 1 [sfu]; NaN: the mean of the case's space weather
  /// over year - 1.
  double solar_flux = std::numeric_limits<double>::quiet_NaN();
  bool clamp_low_inclination = false;  ///< below 28.5 deg use Psi(28.5 deg)
  double density = 2700.0;             ///< debris density for the masses [kg/m^3] (aluminium)
};

}  // namespace satforge
