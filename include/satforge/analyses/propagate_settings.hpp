#pragma once
/// @file propagate_settings.hpp  Settings of the `propagate` analysis: built by the case reader (an
/// analyses: entry), by Python or by C++; checked by its analysis_entry<>::validate(). SI units.
#include <vector>

#include "satforge/frames/frame_id.hpp"

namespace satforge {

/// The `propagate` analysis: a state table in the chosen frames, geodetic coordinates and
/// osculating Keplerian elements along the output grid.
struct propagate_analysis_settings {
  std::vector<frame_id> frames = {frame_id::gcrf};  ///< frames of the state tables
  bool geodetic = true;   ///< add latitude, longitude, height (WGS-84) from ITRF
  bool elements = true;   ///< add a table of osculating Keplerian elements
};

}  // namespace satforge
