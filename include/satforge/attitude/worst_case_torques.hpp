#pragma once
/// @file worst_case_torques.hpp  The worst-case disturbance-torque budget as mission studies make
/// it by hand (Larson & Wertz, Space Mission Analysis and Design, 3rd ed., 1999, sec. 11.1,
/// Table 11-9; the IAC 2004 microsatellite paper, sec. D; the HAUSAT-1 paper, Table IV): per
/// torque a force, an arm from the centre of mass to the centre of pressure, the worst-case
/// density, field and orientation, and the torque F |arm|, every assumption written out.
#include <string>
#include <vector>

#include "satforge/attitude/disturbance_torque.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/math.hpp"
#include "satforge/core/types.hpp"
#include "satforge/spacecraft/mass_properties.hpp"
#include "satforge/spacecraft/panel.hpp"

namespace satforge {

/// The inputs of the hand budget (SI).
struct worst_case_inputs {
  std::vector<panel> panels;            ///< outer panels, body axes
  mass_properties mass;                 ///< centre of mass and inertia, body axes
  vec3 residual_dipole = vec3::Zero();  ///< [A m^2], body axes
  double gm = constants::earth_gm;      ///< [m^3/s^2]
  double orbit_radius = 0.0;            ///< lowest orbit radius [m], > 0
  double density = 0.0;                 ///< worst-case (highest) air density [kg/m^3], >= 0
  double speed = 0.0;                   ///< flow speed relative to the atmosphere [m/s], >= 0
  /// Direction of the spacecraft's motion through the air, body axes; zero: the direction that
  /// maximises F |arm| (searched over the six axes and 4,000 directions of a Fibonacci sphere).
  vec3 velocity_direction = vec3::Zero();
  /// > 0: the drag force uses this reference area [m^2] instead of the panels' projected area
  /// (the centre of pressure still comes from the panels).
  double drag_area = 0.0;
  double solar_pressure = constants::solar_pressure_1au;  ///< [N/m^2], >= 0 (no eclipse: worst case)
  /// Direction from the spacecraft to the Sun, body axes; zero: the worst direction (as above).
  vec3 sun_direction = vec3::Zero();
  double srp_area = 0.0;  ///< > 0: the SRP force uses this area [m^2] (as drag_area)
  /// Deviation of the principal axes from the local vertical [rad]; 45 deg is the worst.
  double gravity_gradient_angle = pi / 4.0;
  double field_max = 0.0;  ///< highest field magnitude on the orbit [T], >= 0
  /// Arm convention of the drag and SRP lines. false (the IAC 2004 paper's): T = |F| |CP - CM|,
  /// the force taken normal to the whole arm (an upper bound). true (SMAD's cp - cg offset): the
  /// panel model's |sum (c_i - CM) x F_i|, only the arm normal to the force.
  bool normal_arm = false;
};

/// One line of the budget.
struct worst_case_torque {
  std::string name;                        ///< "aerodynamic", "solar radiation", ...
  double force = 0.0;                      ///< |F| [N] (0 for gravity gradient and magnetic)
  vec3 direction = vec3::Zero();           ///< flow (velocity) or Sun direction used, body axes (unit)
  double area = 0.0;                       ///< area the force used [m^2]
  double panel_area = 0.0;                 ///< projected area of the panels [m^2]
  vec3 centre_of_pressure = vec3::Zero();  ///< body axes [m]
  vec3 arm = vec3::Zero();                 ///< centre of pressure - centre of mass [m]
  /// The hand-budget torque [N m]: for drag and SRP |F| |arm| (an upper bound: it takes the force
  /// normal to the arm), or with normal_arm |torque_vector|; the worst-case formula for gravity
  /// gradient, |m| B_max for magnetic.
  double torque = 0.0;
  /// The torque vector of the panel model in the same orientation, arm_i x F_i summed over the
  /// panels [N m] (zero vector for gravity gradient and magnetic, whose formula has no direction).
  vec3 torque_vector = vec3::Zero();
  std::vector<std::string> assumptions;    ///< every assumption, as report text
};

/// The four lines and their sum.
struct worst_case_budget {
  worst_case_torque aerodynamic, solar_radiation, gravity_gradient, magnetic;
  double total = 0.0;  ///< sum of the four torques [N m] (all at their worst at once)

  /// The line of `torque`.
  const worst_case_torque& line(disturbance_torque torque) const {
    switch (torque) {
      case disturbance_torque::aerodynamic: return aerodynamic;
      case disturbance_torque::solar_radiation: return solar_radiation;
      case disturbance_torque::gravity_gradient: return gravity_gradient;
      case disturbance_torque::magnetic: break;
    }
    return magnetic;
  }
};

/// The hand budget of `in`.
/// @throws invalid_input naming the input on a negative density, speed, pressure or field, a
///         non-positive orbit radius or gm, or panels that are not exposed in a given direction.
worst_case_budget compute_worst_case_torques(const worst_case_inputs& in);

}  // namespace satforge
