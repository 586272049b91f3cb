#pragma once
/// @file impacts_settings.hpp  Settings of the `impacts` analysis: built by the case reader (an
/// analyses: entry), by Python or by C++; checked by its analysis_entry<>::validate(). SI units.
#include <string>
#include <vector>

namespace satforge {

/// One particle of the `impacts` analysis: a mass, or a diameter and density.
struct impact_particle_settings {
  std::string name;
  double mass = 0.0;      ///< [kg]; 0: from diameter and density
  double diameter = 0.0;  ///< [m]
  double density = 0.0;   ///< [kg/m^3]
  double speed = 10e3;    ///< impact speed relative to the spacecraft [m/s]
};

/// The `impacts` analysis: energies against an impact strength, expected impacts over the
/// mission and the probability of none, a single-wall ballistic limit.
struct impacts_analysis_settings {
  std::vector<impact_particle_settings> particles;
  double impact_strength = 0.78;  ///< of the exposed material [J] (25 um Kapton: 0.78 J)
  double area = 1.0;              ///< exposed area [m^2]
  double mission_duration = 5.0 * 365.25 * 86400.0;  ///< [s]
  double wall_thickness = 0.0;    ///< aluminium wall for the ballistic limit [m]; 0: none
};

}  // namespace satforge
