#pragma once
/// @file disturbance_torque.hpp  The four environmental disturbance torques of a spacecraft
/// (Larson & Wertz, Space Mission Analysis and Design, 3rd ed., 1999, sec. 11.1) and their one
/// name table, as case files name them (actuator_sizing.wheel_torques, disturbance_torques.compare).
#include <array>
#include <string_view>

#include "satforge/core/name_table.hpp"

namespace satforge {

/// A disturbance torque.
enum class disturbance_torque {
  aerodynamic,       ///< drag about the centre of mass
  solar_radiation,   ///< solar radiation pressure about the centre of mass
  gravity_gradient,  ///< the gravity gradient on the inertia
  magnetic,          ///< the residual dipole in the Earth's field
};

/// The one name table of disturbance_torque.
inline constexpr name_table<disturbance_torque, 4> disturbance_torque_names{
    {{{disturbance_torque::aerodynamic, "aerodynamic"},
      {disturbance_torque::solar_radiation, "solar_radiation"},
      {disturbance_torque::gravity_gradient, "gravity_gradient"},
      {disturbance_torque::magnetic, "magnetic"}}},
    "a disturbance torque"};

/// The four torques in the order budgets list them.
inline constexpr std::array<disturbance_torque, 4> disturbance_torques{
    disturbance_torque::aerodynamic, disturbance_torque::solar_radiation, disturbance_torque::gravity_gradient,
    disturbance_torque::magnetic};

/// "aerodynamic", "solar_radiation", "gravity_gradient" or "magnetic".
inline std::string_view to_string(disturbance_torque torque) { return disturbance_torque_names.to_string(torque); }

}  // namespace satforge
