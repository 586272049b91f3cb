#pragma once
/// @file torque_results.hpp  What the disturbance_torques analysis leaves for actuator_sizing.
#include <optional>
#include <string>

#include "satforge/analyses/disturbance_torques_choices.hpp"
#include "satforge/attitude/torque_statistics.hpp"
#include "satforge/attitude/worst_case_torques.hpp"
#include "satforge/spacecraft/mass_properties.hpp"

namespace satforge {

/// The torques of a disturbance_torques analysis and the orbit facts sizing needs.
struct disturbance_torque_result {
  torque_analysis_mode mode = torque_analysis_mode::worst_case;
  double orbit_period = 0.0;   ///< osculating period at the case epoch [s]
  double field_min = 0.0;      ///< smallest |B| (IGRF) on the evaluated orbit [T]
  double field_max = 0.0;      ///< largest |B| on the evaluated orbit [T]
  mass_properties mass;        ///< the spacecraft's mass properties
  std::optional<worst_case_budget> worst_case;   ///< mode worst_case
  std::optional<torque_statistics> total;        ///< mode time_history: the sum of the four torques
};

}  // namespace satforge
