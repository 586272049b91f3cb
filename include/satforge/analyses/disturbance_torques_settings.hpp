#pragma once
/// @file disturbance_torques_settings.hpp  Settings of the `disturbance_torques` analysis: built by the case reader (an
/// analyses: entry), by Python or by C++; checked by its analysis_entry<>::validate(). SI units.
#include <string>
#include <utility>
#include <vector>

#include "satforge/analyses/disturbance_torques_choices.hpp"
#include "satforge/attitude/attitude_profile.hpp"
#include "satforge/attitude/disturbance_torque.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/math.hpp"
#include "satforge/core/types.hpp"

namespace satforge {

/// The `disturbance_torques` analysis: the four disturbance torques (aerodynamic, solar
/// radiation, gravity gradient, magnetic) on the case's spacecraft geometry and mass model, as a
/// worst-case hand budget or as a time history along the propagated orbit. The density is the
/// case's environment's (case_settings::environment: atmosphere model and space weather).
struct disturbance_torques_settings {
  torque_analysis_mode mode = torque_analysis_mode::worst_case;
  attitude_profile_settings attitude;     ///< the pointing profile (time_history; nadir by default)
  double density = 0.0;        ///< worst_case: > 0 replaces the environment's highest density [kg/m^3]
  double solar_pressure = constants::solar_pressure_1au;  ///< at 1 au [N/m^2]
  /// worst_case: the spacecraft's direction of flight in body axes (zero: the worst found).
  vec3 velocity_direction = vec3::Zero();
  vec3 sun_direction = vec3::Zero();  ///< worst_case: towards the Sun, body axes (zero: the worst)
  double drag_area = 0.0;             ///< worst_case: > 0 replaces the projected area [m^2]
  double srp_area = 0.0;              ///< worst_case: > 0 replaces the projected area [m^2]
  double gravity_gradient_angle = pi / 4.0;  ///< worst_case: [rad]
  /// worst_case: distance (T = F |CP - CM|, the IAC 2004 paper's) or normal (the panel model's
  /// |arm x F|, SMAD's cp - cg offset normal to the force).
  torque_arm_convention torque_arm = torque_arm_convention::distance;
  bool eclipse = true;                ///< time_history: Earth's conical shadow on SRP
  /// The orbit the torques are evaluated on: the case's orbit and propagator over `orbits`
  /// periods every `step` (worst_case: for the highest density and field, the lowest radius and
  /// the field range; time_history: the history itself).
  double orbits = 15.0;
  double step = 30.0;  ///< [s]
  /// worst_case: published torques printed beside the computed ones, (torque, value [N m]).
  std::vector<std::pair<disturbance_torque, double>> compare;
  std::string compare_source;  ///< where the compared values come from (report text)
  /// The case's own assumptions (what a paper leaves open), printed as notes of the section.
  std::vector<std::string> assumptions;
};

}  // namespace satforge
