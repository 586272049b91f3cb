#pragma once
/// @file disturbance_torques_analysis.hpp  The `disturbance_torques` analysis: the four
/// disturbance torques on the case's spacecraft, as a worst-case hand budget or as a time history
/// along the propagated orbit (cases/README.md, "disturbance_torques").
#include <string>
#include <vector>

#include "satforge/analyses/analysis_entry.hpp"
#include "satforge/attitude/torque_history.hpp"

namespace satforge {

/// The spacecraft of the torque analyses, built from the case, and the assumptions made.
struct case_torque_spacecraft {
  torque_spacecraft model;
  std::vector<std::string> notes;
};

/// Panels: the six faces of spacecraft.body (box_panels, C_D = spacecraft.drag_coefficient,
/// optics spacecraft.surface) and spacecraft.panels. Mass properties: mass_properties_of the
/// components (checked against the body box when components_inside_body), or without components
/// the body box as a uniform solid of spacecraft.mass. Throws invalid_input (with the spacecraft's
/// location) when neither components nor a body give the mass distribution.
case_torque_spacecraft torque_spacecraft_of(const case_settings& settings);

/// Where the torque analyses sample the case's trajectory: `orbits` periods (osculating at the
/// epoch, `period` [s]) every `step` [s]. Throws invalid_input for an open orbit.
struct torque_sampling {
  double period = 0.0;
  std::vector<double> times;  ///< [s since the case epoch]
};
torque_sampling torque_sampling_of(const case_settings& settings, double orbits, double step);

/// Registry entry of `disturbance_torques`. run() stores its result in context.torques and
/// returns the report section: worst_case - per torque the force, area, centre of pressure, arm,
/// torque and assumptions, the IGRF field range on the orbit; time_history - per torque and axis
/// the maximum, RMS, secular torque and momentum per orbit and cyclic momentum, and the history as
/// a table.
template <>
struct analysis_entry<disturbance_torques_settings> {
  static constexpr analysis_info info{"disturbance_torques", true, true};
  static void validate(const disturbance_torques_settings& s, const analysis_check& check);
  static report_section run(const disturbance_torques_settings& s, analysis_context& context);
  static void request(const disturbance_torques_settings& s, const case_settings& c, std::vector<double>& times);
};

}  // namespace satforge
