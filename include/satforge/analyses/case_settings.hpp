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

#include "satforge/analyses/design_settings.hpp"
#include "satforge/analyses/lifetime_settings.hpp"
#include "satforge/analyses/disturbance_torques_choices.hpp"
#include "satforge/analyses/report.hpp"
#include "satforge/atmosphere/atmosphere_settings.hpp"
#include "satforge/attitude/attitude_profile.hpp"
#include "satforge/attitude/disturbance_torque.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/input_location.hpp"
#include "satforge/core/math.hpp"
#include "satforge/core/types.hpp"
#include "satforge/environment/surface_facing.hpp"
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
};

/// The `propagate` analysis: a state table in the chosen frames, geodetic coordinates and
/// osculating Keplerian elements along the output grid.
struct propagate_analysis_settings {
  std::vector<frame_id> frames = {frame_id::gcrf};  ///< frames of the state tables
  bool geodetic = true;   ///< add latitude, longitude, height (WGS-84) from ITRF
  bool elements = true;   ///< add a table of osculating Keplerian elements
};

/// The `atomic_oxygen` analysis: atomic-oxygen flux, fluence and erosion depth on one surface
/// along the case orbit (environment/atomic_oxygen.hpp), per UTC day and year.
struct atomic_oxygen_analysis_settings {
  std::string material = "kapton_h";  ///< key of data/environment/erosion_yields.csv
  /// Calendar years exposed, first..last (UTC); 0 and 0: the case epoch + propagation duration.
  int first_year = 0;
  int last_year = 0;
  double step = 60.0;                 ///< sampling step [s], > 0
  /// ram (facing the flow) or a local orbital frame (rsw, lvlh, lvlh_ccsds, vnc) with `normal`
  /// the surface normal in it.
  surface_facing surface = surface_facing::ram;
  vec3 normal = vec3(0.0, 1.0, 0.0);  ///< [-], used with a local-frame surface
  bool thermal = false;               ///< the thermal-speed correction
  /// Published depths to compare with, per year from first_year [m] (empty: no comparison).
  std::vector<double> reference_depths;
  std::string reference_source;       ///< where the reference depths come from
};

/// The `meteoroids` analysis: the Grün flux at the orbit (environment/meteoroids.hpp).
struct meteoroids_analysis_settings {
  /// Masses of the cumulative-flux table [kg] (default: 1e-18 g to 1 g, one per decade).
  std::vector<double> masses;
  double density = 2500.0;  ///< meteoroid density for the diameters [kg/m^3]
};

/// The `debris` analysis: the NASA-91 flux at the orbit (environment/debris.hpp).
struct debris_analysis_settings {
  std::vector<double> diameters;  ///< [m] (default: 1e-3 cm to 1 m, one per decade)
  int year = 0;                   ///< 0: the case epoch's year
  /// S: 13-month smoothed F10.7 of year - 1 [sfu]; NaN: the mean of the case's space weather
  /// over year - 1.
  double solar_flux = std::numeric_limits<double>::quiet_NaN();
  bool clamp_low_inclination = false;  ///< below 28.5 deg use Psi(28.5 deg)
  double density = 2700.0;             ///< debris density for the masses [kg/m^3] (aluminium)
};

/// One particle of the `impacts` analysis: a mass, or a diameter and density.
struct impact_particle_settings {
  std::string name;
  double mass = 0.0;      ///< [kg]; 0: from diameter and density
  double diameter = 0.0;  ///< [m]
  double density = 0.0;   ///< [kg/m^3]
  double speed = 10e3;    ///< impact speed relative to the spacecraft [m/s]
};

/// The `impacts` analysis: energies against an impact strength, expected impacts over the
/// mission and the probability of none, a single-wall ballistic limit.
struct impacts_analysis_settings {
  std::vector<impact_particle_settings> particles;
  double impact_strength = 0.78;  ///< of the exposed material [J] (25 um Kapton: 0.78 J)
  double area = 1.0;              ///< exposed area [m^2]
  double mission_duration = 5.0 * 365.25 * 86400.0;  ///< [s]
  double wall_thickness = 0.0;    ///< aluminium wall for the ballistic limit [m]; 0: none
};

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

/// Parameters of one analysis: one alternative per analysis, and so the registry of the analyses
/// (analysis_registry.hpp): adding an analysis adds its settings type here, an analysis_entry
/// beside its runner and a reader in src/io/ (docs/adding-an-analysis.md).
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

  /// Cross-field checks (e.g. step <= duration, e and a consistent); throws invalid_input naming
  /// the location, the key, the value and what was expected.
  void validate() const;
};

}  // namespace satforge
