#pragma once
/// @file disturbance_torques_choices.hpp  The choices of the disturbance_torques analysis
/// (case_settings.hpp, disturbance_torques_settings) and their name tables.
#include <string_view>

#include "satforge/core/name_table.hpp"

namespace satforge {

/// How the disturbance torques are evaluated.
enum class torque_analysis_mode {
  worst_case,    ///< the hand budget (attitude/worst_case_torques.hpp)
  time_history,  ///< along the orbit in an attitude profile (attitude/torque_history.hpp)
};

/// The one name table of torque_analysis_mode.
inline constexpr name_table<torque_analysis_mode, 2> torque_analysis_mode_names{
    {{{torque_analysis_mode::worst_case, "worst_case"}, {torque_analysis_mode::time_history, "time_history"}}},
    "a torque analysis mode"};

/// "worst_case" or "time_history".
inline std::string_view to_string(torque_analysis_mode mode) { return torque_analysis_mode_names.to_string(mode); }

/// The arm of the worst-case drag and SRP torques (worst_case_inputs::normal_arm).
enum class torque_arm_convention {
  distance,  ///< T = F |CP - CM| (the IAC 2004 paper's)
  normal,    ///< the panel model's |arm x F| (SMAD's cp - cg offset normal to the force)
};

/// The one name table of torque_arm_convention.
inline constexpr name_table<torque_arm_convention, 2> torque_arm_convention_names{
    {{{torque_arm_convention::distance, "distance"}, {torque_arm_convention::normal, "normal"}}},
    "a torque arm convention"};

/// "distance" or "normal".
inline std::string_view to_string(torque_arm_convention arm) { return torque_arm_convention_names.to_string(arm); }

}  // namespace satforge
