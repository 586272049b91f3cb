#pragma once
/// @file atomic_oxygen_settings.hpp  Settings of the `atomic_oxygen` analysis: built by the case reader (an
/// analyses: entry), by Python or by C++; checked by its analysis_entry<>::validate(). SI units.
#include <string>
#include <vector>

#include "satforge/core/types.hpp"
#include "satforge/environment/surface_facing.hpp"

namespace satforge {

/// The `atomic_oxygen` analysis: atomic-oxygen flux, fluence and erosion depth on one surface
/// along the case orbit (environment/atomic_oxygen.hpp), per UTC day and year.
struct atomic_oxygen_analysis_settings {
  std::string material = "kapton_h";  ///< key of data/environment/erosion_yields.csv
  /// Calendar years exposed, first..last (UTC); 0 and 0: the case epoch + propagation duration.
  int first_year = 0;
  int last_year = 0;
  double step = 60.0;                 ///< sampling step [s], > 0
  /// ram (facing the flow) or a local orbital frame (rsw, lvlh, lvlh_ccsds, vnc) with `normal`
  /// the surface normal in it.
  surface_facing surface = surface_facing::ram;
  vec3 normal = vec3(0.0, 1.0, 0.0);  ///< [-], used with a local-frame surface
  bool thermal = false;               ///< the thermal-speed correction
  /// Published depths to compare with, per year from first_year [m] (empty: no comparison).
  std::vector<double> reference_depths;
  std::string reference_source;       ///< where the reference depths come from
};

}  // namespace satforge
