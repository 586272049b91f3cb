#pragma once
/// @file actuator_sizing_settings.hpp  Settings of the `actuator_sizing` analysis: built by the case reader (an
/// analyses: entry), by Python or by C++; checked by its analysis_entry<>::validate(). SI units.
#include <vector>

#include "satforge/attitude/disturbance_torque.hpp"
#include "satforge/core/math.hpp"
#include "satforge/core/name_table.hpp"

namespace satforge {

/// The body axes by name (actuator_sizing.wheel_axis: 0 x, 1 y, 2 z).
inline constexpr name_table<int, 3> body_axis_names{{{{0, "x"}, {1, "y"}, {2, "z"}}}, "a body axis"};

/// The `actuator_sizing` analysis: reaction wheel, magnetorquers, momentum unloading and B-dot
/// detumbling from the result of an earlier disturbance_torques analysis.
struct actuator_sizing_settings {
  /// Which worst-case torques the wheel counters; time_history: the body axis of the wheel instead.
  std::vector<disturbance_torque> wheel_torques{disturbance_torques.begin(), disturbance_torques.end()};
  /// Which worst-case torques the magnetorquers of the axes without a wheel counter.
  std::vector<disturbance_torque> magnetorquer_torques{disturbance_torques.begin(), disturbance_torques.end()};
  int wheel_axis = 1;                 ///< time_history: 0 x, 1 y (pitch), 2 z
  double wheel_momentum = 4.0;        ///< wheel capacity [N m s], > 0
  double wheel_max_torque = 0.0;      ///< the chosen wheel's torque [N m] (0: not given)
  double wheel_mass = 0.0;            ///< [kg] (report only; 0: not given)
  double torque_margin = 0.0;         ///< required torque = T (1 + margin)
  double momentum_margin = 0.0;       ///< required momentum = H (1 + margin)
  double dipole_margin = 0.0;         ///< required dipole = m (1 + margin)
  double unloading_time = 0.0;        ///< [s]; 0: unloading_orbits orbit periods
  double unloading_orbits = 2.0;      ///< unloading time in orbits (when unloading_time is 0)
  double field_min = 0.0;             ///< > 0: also size with this B_min [T] (e.g. a published one)
  double magnetorquer_dipole = 0.0;   ///< the chosen torquer's linear dipole [A m^2] (0: not given)
  double magnetorquer_saturation_dipole = 0.0;  ///< [A m^2] (report only)
  double magnetorquer_mass = 0.0;     ///< [kg] (report only)
  int magnetorquers = 3;              ///< number of torquers (report only)
  double initial_rate = 10.0 * deg;   ///< detumbling: initial rate [rad/s]
  double final_rate = 0.1 * deg;      ///< detumbling: final rate [rad/s]
};

}  // namespace satforge
