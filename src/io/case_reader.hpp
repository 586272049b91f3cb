#pragma once
/// @file case_reader.hpp  (internal to src/io) The case reader: a case file's YAML -> case_settings,
/// one file per section: case_loader.cpp (the case as a whole, the shared readers, load_case_*),
/// read_orbit.cpp, read_propagation.cpp (and event_reader.cpp), read_spacecraft.cpp,
/// read_forces.cpp, read_environment.cpp, read_analyses.cpp, read_environment_analyses.cpp,
/// read_design.cpp and read_output.cpp. It reads types, units and names (a map where a number is
/// expected, an unknown key or name with a "did you mean", a unit of the wrong dimension) and
/// records the defaults it applies; yaml_value records where each key came from
/// (case_settings::locations); the values themselves are checked by case_settings::validate().
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../core/number_text.hpp"
#include "satforge/analyses/analysis_entry.hpp"
#include "satforge/analyses/case_settings.hpp"
#include "satforge/io/quantity.hpp"
#include "yaml_value.hpp"

namespace satforge::io_detail {

using text_detail::number_text;

// Case-file default units of plain numbers (cases/README.md, "Units").
inline constexpr std::string_view length_unit = "km";
inline constexpr std::string_view angle_unit = "deg";
inline constexpr std::string_view time_unit = "s";
inline constexpr std::string_view velocity_unit = "km/s";
inline constexpr std::string_view gm_unit = "m^3/s^2";
inline constexpr std::string_view mass_unit = "kg";
inline constexpr std::string_view area_unit = "m^2";
/// propagation.position_tolerance: plain numbers in m (not km: tolerances are small).
inline constexpr std::string_view tolerance_unit = "m";

/// What a density is (the reader's message for a value that is no density).
inline constexpr std::string_view density_expected = "a density > 0, e.g. 3.614e-13 kg/m^3";

/// `si` in `unit` for a report note, e.g. "86400 s", "6378.137 km", "2.2" (no unit).
inline std::string quantity_text(double si, dimension dim, std::string_view unit) {
  if (unit.empty()) return number_text(si);
  return number_text(si / unit_factor(unit, dim)) + " " + std::string(unit);
}

template <std::size_t N>
std::vector<std::string_view> to_vector(const std::array<std::string_view, N>& a) {
  return {a.begin(), a.end()};
}

inline std::string list_text(const std::vector<std::string>& items) {
  std::string s = "[";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i > 0 ? ", " : "") + items[i];
  return s + "]";
}

/// "[a, b]": the names of enum values (their to_string).
template <class Enum>
std::string list_text(const std::vector<Enum>& values) {
  std::vector<std::string> names;
  for (const Enum v : values) names.emplace_back(to_string(v));
  return list_text(names);
}

/// Reads the case file's values, recording every default it applies.
class case_reader {
 public:
  /// A reader that fills `out` (whose `file` names the case file, for relative paths).
  explicit case_reader(case_settings& out) : m_out(out) {}
  /// Reads the document `root` into the settings, section by section.
  void read(const yaml_value& root);

 private:
  void note_default(const std::string& key, const std::string& value);
  /// "propagation.propagator is kepler (at x.yaml:8:15)" or "... is kepler (the default)".
  std::string propagator_text() const;
  /// Throws unless `v` is absent or the propagator is numerical (`v` is an option of it only).
  void require_numerical(const std::optional<yaml_value>& v) const;
  /// true/false (as yaml_value::as_bool), or nullopt for a map (read by the caller).
  static std::optional<bool> switch_or_map(const yaml_value& v, std::string_view expected);
  /// An optional boolean `<map key>.<name>`, or `fallback` (recorded as a default).
  bool optional_bool(const std::optional<yaml_map>& map, const std::string& key, std::string_view name, bool fallback);
  /// An integer (its range is validate()'s); `expected` says which (and why).
  static int read_integer(const yaml_value& v, const std::string& expected);
  /// A density in kg/m^3 ("3.614e-13 kg/m^3", "3.614e-16 g/cm^3", or a plain number in kg/m^3).
  /// (quantity.hpp has no density dimension: the unit is checked as a mass per volume,
  /// `m^3 <unit>` being a mass.)
  static double read_density(const yaml_value& v);
  /// The value of `name` in `map` (which may be absent: a section left out or left empty).
  static std::optional<yaml_value> entry(const std::optional<yaml_map>& map, std::string_view name);
  /// An optional quantity `<section>.<name>`: its value, or `fallback`, recorded as a default in
  /// `unit` (a number with `label` after it, e.g. "150 sfu", when given).
  double optional_quantity(const std::optional<yaml_map>& map, const std::string& section, std::string_view name,
                           dimension dim, std::string_view unit, double fallback, std::string_view label = {});
  double required_quantity(const yaml_map& map, std::string_view name, dimension dim, std::string_view unit);
  void read_epoch(const yaml_value& v);
  void read_orbit(const yaml_value& v);
  void read_keplerian(const yaml_value& v);
  void read_circular(const yaml_value& v);
  void read_cartesian(const yaml_value& v);
  /// orbit.tle: [line1, line2], {line1, line2, name}, or {file, catalog_number} (a TLE file of
  /// 2- or 3-line sets, relative to the case file). TLE errors name the YAML value's position,
  /// the key and the TLE's own line and columns.
  void read_tle(const yaml_value& v);
  /// A frame name (parse_frame_id's names and aliases); `suggest` are the names offered when
  /// the name is unknown.
  frame_id read_frame(const yaml_value& v, const std::vector<std::string_view>& suggest);
  /// A name from `names` (with a "did you mean" for anything else).
  std::string read_name(const yaml_value& v, const std::vector<std::string_view>& names, std::string_view what);
  void read_propagation(const std::optional<yaml_value>& v);
  void read_spacecraft(const std::optional<yaml_value>& v);
  /// Whether `analyses` lists an analysis whose registry row has `flag` (a scalar name or a one-key map).
  static bool lists_analysis_where(const std::optional<yaml_value>& analyses, bool analysis_info::*flag);
  /// The names of the analyses whose registry row has `flag`, e.g. "atomic_oxygen, debris".
  static std::string analyses_where(bool analysis_info::*flag);
  /// spacecraft.mass from the components: without a mass, the components' sum (validate()
  /// compares a given mass with it).
  void check_component_mass(const std::optional<yaml_map>& m, spacecraft_settings& sc);
  /// The surface keys of `m` (absorptivity, specular_reflectivity, diffuse_reflectivity and,
  /// when `with_cd`, drag_coefficient) over `s` (validate() checks the fractions and their sum).
  surface_properties read_surface(const yaml_map& m, surface_properties s, bool with_cd);
  /// spacecraft.body, surface, panels, components, components_inside_body, residual_dipole.
  void read_spacecraft_model(const std::optional<yaml_map>& m, const std::optional<yaml_value>& v);
  /// A panel as read: make_panel's unit normal, the values as given (validate() checks them at
  /// their positions; make_panel would check them here, without).
  static panel panel_as_read(double area, const vec3& normal, const vec3& centre, const surface_properties& surface);
  /// One spacecraft.components entry, its values as given: the component factories
  /// (mass_component.hpp) give the shape and frame, validate() checks the values at their positions.
  mass_component read_component(const yaml_value& item);
  void read_forces(const std::optional<yaml_value>& v);
  void read_gravity(const std::optional<yaml_value>& v);
  void read_drag(const std::optional<yaml_value>& v);
  /// The case's `environment:` section: the atmosphere model, its parameters, the space weather.
  void read_environment(const std::optional<yaml_value>& v);
  /// A path as written, relative to the case file's folder unless absolute.
  std::string case_relative(const std::string& written) const;
  /// A data file as written: default (the shipped one, kept as the word), or a path (case_relative).
  std::string data_file(const std::string& written) const;
  /// environment.space_weather: default | a file path | {file: ..., fallback_to_predictions,
  /// predicted_ap} | {constant: {f107, f107a, ap}} | {monthly_f107: {year: [12 values]}, ap}.
  void read_space_weather(const yaml_value& v);
  /// environment.space_weather.scenario: percentile | repeat_cycles | {extension, percentile,
  /// phase_shift, file, monthly_predictions}.
  void read_scenario_space_weather(const yaml_value& form);
  /// What environment.space_weather may be for atmosphere jb2008.
  static constexpr std::string_view jb2008_space_weather_expected =
      "{jb2008: default}, {jb2008: {solfsmy: <path>, dtcfile: <path>}} (each default or a path relative to the case "
      "file) or {jb2008: {constant: {f10: 150, s10: 140, m10: 145, y10: 130, f10b, s10b, m10b, y10b, dstdtc: 0}}}";
  /// environment.space_weather.jb2008: default | {solfsmy, dtcfile} | {constant: {JB2008 indices}}.
  void read_jb2008_space_weather(const yaml_value& v);
  /// space_weather.jb2008.constant: the daily F10, S10, M10, Y10 (required), their 81-day means
  /// (default: the daily value) and dTc (default 0 K).
  jb2008_indices read_jb2008_indices(const yaml_value& v);
  void read_srp(const std::optional<yaml_value>& v);
  /// forces.ephemeris: de421 (default) | analytic | {file: <path>} (relative to the case file).
  void read_ephemeris(const std::optional<yaml_value>& v);
  void read_analyses(const yaml_value& v);
  void read_parameters(design_sso_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_design_sso(v, k); }
  void read_parameters(design_rgt_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_design_rgt(v, k); }
  void read_parameters(design_frozen_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_design_frozen(v, k); }
  void read_parameters(design_walker_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_design_walker(v, k); }
  void read_parameters(atomic_oxygen_analysis_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_atomic_oxygen(v, k); }
  void read_parameters(meteoroids_analysis_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_meteoroids(v, k); }
  void read_parameters(debris_analysis_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_debris(v, k); }
  void read_parameters(impacts_analysis_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_impacts(v, k); }
  void read_parameters(disturbance_torques_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_disturbance_torques(v, k); }
  void read_parameters(actuator_sizing_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_actuator_sizing(v, k); }
  void read_parameters(propagate_analysis_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_propagate(v, k); }
  void read_parameters(lifetime_analysis_settings& s, const std::optional<yaml_value>& v, const std::string& k) { s = read_lifetime(v, k); }
  /// A list of quantities of one dimension (each as in as_quantity).
  static std::vector<double> read_quantities(const yaml_value& v, dimension dim, std::string_view unit,
                                             std::string_view expected);
  /// atomic_oxygen: {material, years: 2005-2009 | 2005, step, surface: ram | <local frame>,
  /// normal, thermal, reference: {depths: [...], source}}.
  atomic_oxygen_analysis_settings read_atomic_oxygen(const std::optional<yaml_value>& v, const std::string& key);
  /// meteoroids: {masses: [...], density}.
  meteoroids_analysis_settings read_meteoroids(const std::optional<yaml_value>& v, const std::string& key);
  /// debris: {diameters: [...], year, solar_flux, clamp_low_inclination, density}.
  debris_analysis_settings read_debris(const std::optional<yaml_value>& v, const std::string& key);
  /// impacts: {impact_strength, area, mission_duration, wall_thickness, particles: [{name, mass
  /// | diameter + density, speed}]}.
  impacts_analysis_settings read_impacts(const std::optional<yaml_value>& v, const std::string& key);
  propagate_analysis_settings read_propagate(const std::optional<yaml_value>& v, const std::string& key);
  /// lifetime: {method, stop_altitude, max_duration, rule, step, quadrature_points, monte_carlo:
  /// {samples, seed, drag_coefficient, drag_area, mass, semi_major_axis, eccentricity, percentile}}.
  lifetime_analysis_settings read_lifetime(const std::optional<yaml_value>& v, const std::string& key);
  // --- orbit design analyses (cases/README.md, "Orbit design") --------------------------------
  /// The parameters map of a design analysis (required: these analyses have no sensible default).
  yaml_map design_map(const std::optional<yaml_value>& v, const std::string& key,
                      const std::vector<std::string_view>& keys, const std::string& expected) const;
  design_sso_settings read_design_sso(const std::optional<yaml_value>& v, const std::string& key);
  design_rgt_settings read_design_rgt(const std::optional<yaml_value>& v, const std::string& key);
  design_frozen_settings read_design_frozen(const std::optional<yaml_value>& v, const std::string& key);
  design_walker_settings read_design_walker(const std::optional<yaml_value>& v, const std::string& key);
  /// A direction [x, y, z] (non-zero) or the word `worst` (zero: the analysis searches).
  static vec3 read_direction(const yaml_value& v);
  disturbance_torques_settings read_disturbance_torques(const std::optional<yaml_value>& v, const std::string& key);
  actuator_sizing_settings read_actuator_sizing(const std::optional<yaml_value>& v, const std::string& key);
  void read_output(const std::optional<yaml_value>& v);
  case_settings& m_out;
  bool m_notes = true;            ///< whether note_default records (off for unused sections)
  bool m_torques = false;         ///< the case lists a torque analysis (disturbance_torques, actuator_sizing)
  bool m_force_model = false;     ///< the case lists an analysis that builds the force model (lifetime)
  bool m_space_weather_analysis = false;  ///< the case lists an analysis reading space weather (atomic_oxygen, debris)
  std::string m_propagator_at;    ///< where propagation.propagator is written ("" when defaulted)
  const yaml_value* m_analysis_item = nullptr;  ///< the analyses[] item being read (for messages)
};

}  // namespace satforge::io_detail
