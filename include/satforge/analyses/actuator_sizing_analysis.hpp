#pragma once
/// @file actuator_sizing_analysis.hpp  The `actuator_sizing` analysis: reaction wheel,
/// magnetorquers, momentum unloading and B-dot detumbling from the torques of the latest
/// disturbance_torques analysis (cases/README.md, "actuator_sizing"), with a table in the form of
/// Table 4 of the IAC 2004 microsatellite paper.
#include "satforge/analyses/analysis_entry.hpp"

namespace satforge {

/// Registry entry of `actuator_sizing`. run() throws invalid_input when no disturbance_torques
/// result is in the context.
template <>
struct analysis_entry<actuator_sizing_settings> {
  static constexpr analysis_info info{"actuator_sizing", false, true};
  static void validate(const actuator_sizing_settings& s, const analysis_check& check);
  static report_section run(const actuator_sizing_settings& s, analysis_context& context);
};

}  // namespace satforge
