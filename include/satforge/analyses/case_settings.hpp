#pragma once
/// @file case_settings.hpp  Plain settings structs of a case (what a case file says), built by
/// the YAML loader (io/case_loader.hpp), by Python or by C++ code, and checked by validate().
/// All values are SI (m, s, rad, kg) whatever units the case file used.
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "satforge/analyses/actuator_sizing_settings.hpp"
#include "satforge/analyses/atomic_oxygen_settings.hpp"
#include "satforge/analyses/debris_settings.hpp"
#include "satforge/analyses/design_settings.hpp"
#include "satforge/analyses/disturbance_torques_settings.hpp"
#include "satforge/analyses/impacts_settings.hpp"
#include "satforge/analyses/lifetime_settings.hpp"
#include "satforge/analyses/meteoroids_settings.hpp"
#include "satforge/analyses/propagate_settings.hpp"
#include "satforge/analyses/report.hpp"
#include "satforge/atmosphere/atmosphere_settings.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/input_location.hpp"
#include "satforge/core/math.hpp"
#include "satforge/core/types.hpp"
#include "satforge/forces/force_settings.hpp"
#include "satforge/frames/frame_id.hpp"
#include "satforge/meanelements/tle.hpp"
#include "satforge/propagation/equations_form.hpp"
#include "satforge/propagation/propagator_kind.hpp"
#include "satforge/propagation/sgp4.hpp"
#include "satforge/propagation/event_settings.hpp"
#include "satforge/spacecraft/mass_component.hpp"
#include "satforge/spacecraft/panel.hpp"
#include "satforge/spacecraft/surface_properties.hpp"
#include "satforge/time/eop.hpp"
#include "satforge/time/epoch.hpp"

namespace satforge {

/// The initial orbit of a case, in one of the forms a user writes.
struct orbit_settings {
  enum class form { keplerian, circular, cartesian, tle };
  form kind = form::keplerian;

  // form::keplerian - osculating elements in GCRF
  double semi_major_axis = 0.0;  ///< [m]; negative for hyperbolic orbits
  double eccentricity = 0.0;     ///< [-]
  double inclination = 0.0;      ///< [rad]
  double raan = 0.0;             ///< right ascension of the ascending node [rad]
  double argument_of_periapsis = 0.0;  ///< [rad]
  double anomaly = 0.0;          ///< true anomaly (or mean anomaly when anomaly_is_mean) [rad]
  bool anomaly_is_mean = false;

  // form::circular - a circular orbit at an altitude above constants::earth_radius
  double altitude = 0.0;              ///< [m]
  double argument_of_latitude = 0.0;  ///< [rad] (also uses inclination and raan)

  // form::cartesian
  vec3 position = vec3::Zero();  ///< [m]
  vec3 velocity = vec3::Zero();  ///< [m/s]
  frame_id frame = frame_id::gcrf;

  // form::tle - a NORAD two-line element set: SGP4 mean elements (TEME), validated by the loader
  tle tle_set;
  std::string tle_source;  ///< where the set came from, for reports ("lines at x.yaml:5:3", a file)

  double gm = constants::earth_gm;  ///< central body GM [m^3/s^2]
  input_location where;             ///< where the orbit was given (for run-time errors)
};

/// The one name table of the orbit forms, as the keys of a case's `orbit:` map.
inline constexpr name_table<orbit_settings::form, 4> orbit_form_names{
    {{{orbit_settings::form::keplerian, "keplerian"},
      {orbit_settings::form::circular, "circular"},
      {orbit_settings::form::cartesian, "cartesian"},
      {orbit_settings::form::tle, "tle"}}},
    "an orbit form"};

/// How the orbit is propagated and on which output grid.
struct propagation_settings {
  /// kepler: universal-variable two-body (analytic); numerical: CVODE with the case's forces;
  /// j2_secular: analytic secular J2 drift of the mean elements; sgp4: SGP4/SDP4 of the
  /// orbit's TLE (orbit.tle only).
  propagator_kind propagator = propagator_kind::kepler;
  double duration = 86400.0;          ///< [s], > 0
  double step = 600.0;                ///< output step [s], > 0 and <= duration
  /// numerical: modified equinoctial elements (the default), Cowell or Encke.
  equations_form equations = equations_form::modified_equinoctial;
  double position_tolerance = 1e-5;   ///< numerical: [m], > 0
  /// Earth orientation parameters: "default" (the shipped data/eop/EOP-All.csv), "none" (zero
  /// EOP: UT1 = UTC, no polar motion) or a file (CelesTrak CSV or IERS finals2000A).
  eop_settings eop;
  /// sgp4: the constant set, wgs72 (default, the set TLEs are fitted with), wgs84 or wgs72old
  /// (AIAA 2006-6753 table 1).
  sgp4_gravity_model sgp4_constants = sgp4_gravity_model::wgs72;
  /// sgp4: the operation mode, improved (default) or afspc (AIAA 2006-6753).
  satforge::sgp4_opsmode sgp4_opsmode = satforge::sgp4_opsmode::improved;
  /// numerical: events detected along the propagation (nodes, apsides, eclipses, heights,
  /// instants, impulsive manoeuvres; propagation/event_settings.hpp), in the report's `events`
  /// table; one with `stop` ends the propagation there.
  std::vector<event_settings> events;
  input_location where;
};

/// The case's `environment:` section: the atmosphere model and its space-weather source, used by
/// the drag force term and by the analyses that need the atmosphere (one factory builds them:
/// atmosphere/atmosphere_factory.hpp).
struct environment_settings {
  atmosphere_settings atmosphere;
  /// Default: the shipped space-weather file (data/space_weather/SW-All.csv).
  space_weather_settings space_weather;
  input_location where;  ///< where the section (or its atmosphere) was given

  /// Names, parameter ranges and the space-weather values; throws invalid_input naming the
  /// location, the key, the value and what was expected.
  void validate() const;
  /// As validate(), naming the case file's positions of the keys in `locations` (the case's
  /// case_settings::locations; case_settings::validate() calls this).
  void validate(const input_locations& locations) const;
};

/// Parameters of one analysis: one alternative per analysis, and so the registry of the analyses
/// (analysis_registry.hpp): adding an analysis adds its settings header (<name>_settings.hpp,
/// included above), its type here, an analysis_entry beside its runner and a reader in src/io/
/// (docs/adding-an-analysis.md).
using analysis_parameters =
    std::variant<propagate_analysis_settings, disturbance_torques_settings, actuator_sizing_settings,
                 design_sso_settings, design_rgt_settings, design_frozen_settings, design_walker_settings,
                 atomic_oxygen_analysis_settings, meteoroids_analysis_settings, debris_analysis_settings,
                 impacts_analysis_settings, lifetime_analysis_settings>;

/// One entry of the case's `analyses:` list.
struct analysis_settings {
  analysis_parameters parameters;
  input_location where;
  /// The analysis name, e.g. "propagate" (the registry's name of the parameters' type).
  std::string_view type() const;
};

/// The spacecraft's geometry, mass components and residual dipole (the `spacecraft:` keys the
/// torque analyses use, besides mass and drag_coefficient of spacecraft_settings).
struct spacecraft_model_settings {
  bool has_body = false;             ///< spacecraft.body given
  vec3 body_size = vec3::Zero();     ///< body box edges along x, y, z [m]
  vec3 body_corner = vec3::Zero();   ///< minimum corner of the body box, body axes [m]
  std::vector<panel> panels;         ///< spacecraft.panels: further outer panels
  /// Optical properties of the body faces (spacecraft.surface); their C_D is
  /// spacecraft.drag_coefficient.
  surface_properties surface;
  std::vector<mass_component> components;  ///< spacecraft.components
  bool components_inside_body = true;      ///< check that each component fits the body box
  vec3 residual_dipole = vec3::Zero();     ///< [A m^2], body axes
  input_location where;                    ///< where spacecraft: is written
};

/// Which report files `satforge run --out DIR` writes.
struct output_settings {
  std::vector<report_format> formats = {report_format::text, report_format::json, report_format::csv};
};

/// A whole case.
struct case_settings {
  std::string name;         ///< required
  std::string description;  ///< optional
  std::string file;         ///< the case file path ("" when built in code)
  epoch start;              ///< the case epoch
  orbit_settings orbit;
  spacecraft_settings spacecraft;  ///< mass and cannonball properties (numerical propagation)
  force_settings forces;           ///< the force model of the numerical propagator
  spacecraft_model_settings spacecraft_model;  ///< geometry and mass components (torque analyses)
  environment_settings environment;  ///< atmosphere and space weather (drag, environment analyses)
  propagation_settings propagation;
  std::vector<analysis_settings> analyses;
  output_settings output;
  /// Defaults that were applied because the case did not say, as "key = value (default)"; the
  /// report prints them.
  std::vector<std::string> defaults_applied;
  /// Where each key of the case file was written (file:line:column and the value as written),
  /// recorded by the case loader; validate() names these positions. Empty for settings built
  /// in C++ or Python (messages then name the case, or the section's `where`).
  input_locations locations;

  /// Cross-field checks (e.g. step <= duration, e and a consistent); throws invalid_input naming
  /// the location, the key, the value and what was expected.
  void validate() const;
};

}  // namespace satforge
