#pragma once
/// @file meteoroids_settings.hpp  Settings of the `meteoroids` analysis: built by the case reader (an
/// analyses: entry), by Python or by C++; checked by its analysis_entry<>::validate(). SI units.
#include <vector>

namespace satforge {

/// The `meteoroids` analysis: the Grün flux at the orbit (environment/meteoroids.hpp).
struct meteoroids_analysis_settings {
  /// Masses of the cumulative-flux table [kg] (default: 1e-18 g to 1 g, one per decade).
  std::vector<double> masses;
  double density = 2500.0;  ///< meteoroid density for the diameters [kg/m^3]
};

}  // namespace satforge
