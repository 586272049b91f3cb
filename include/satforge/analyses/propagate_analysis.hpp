#pragma once
/// @file propagate_analysis.hpp  The `propagate` analysis: the case's trajectory on the output
/// grid, as state tables in the chosen frames, geodetic coordinates and osculating elements.
#include <string_view>
#include <vector>

#include "satforge/analyses/analysis_entry.hpp"

namespace satforge {

/// Registry entry of `propagate`. run(): the case's trajectory over [0, duration] every `step`
/// (the last row at `duration` exactly), the propagator's description, initial elements and
/// derived quantities, conservation of energy and angular momentum along the grid (Kepler), the
/// events that occurred (numerical) and the tables.
template <>
struct analysis_entry<propagate_analysis_settings> {
  static constexpr analysis_info info{"propagate", true};
  static void validate(const propagate_analysis_settings& s, const analysis_check& check);
  static report_section run(const propagate_analysis_settings& s, analysis_context& context);
  static void request(const propagate_analysis_settings& s, const case_settings& c, std::vector<double>& times);
};

}  // namespace satforge
