/// @file case_loader.cpp  Case file (YAML) -> case_settings; the schema is cases/README.md.
#include "satforge/io/case_loader.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "../analyses/case_rules.hpp"
#include "../core/number_text.hpp"
#include "did_you_mean.hpp"
#include "event_reader.hpp"
#include "satforge/analyses/analysis_registry.hpp"
#include "satforge/analyses/design_analysis.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/io/local_time.hpp"
#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/environment/erosion_materials.hpp"
#include "satforge/meanelements/omm.hpp"
#include "yaml_value.hpp"

namespace satforge {
namespace {

using io_detail::read_choice;
using io_detail::yaml_map;
using io_detail::yaml_value;
namespace rules = case_rules;
using text_detail::number_text;

// Case-file default units of plain numbers (cases/README.md, "Units").
constexpr std::string_view length_unit = "km";
constexpr std::string_view angle_unit = "deg";
constexpr std::string_view time_unit = "s";
constexpr std::string_view velocity_unit = "km/s";
constexpr std::string_view gm_unit = "m^3/s^2";
constexpr std::string_view mass_unit = "kg";
constexpr std::string_view area_unit = "m^2";
/// propagation.position_tolerance: plain numbers in m (not km: tolerances are small).
constexpr std::string_view tolerance_unit = "m";

/// What a density is (the reader's message for a value that is no density).
constexpr std::string_view density_expected = "a density > 0, e.g. 3.614e-13 kg/m^3";

/// `si` in `unit` for a report note, e.g. "86400 s", "6378.137 km", "2.2" (no unit).
std::string quantity_text(double si, dimension dim, std::string_view unit) {
  if (unit.empty()) return number_text(si);
  return number_text(si / unit_factor(unit, dim)) + " " + std::string(unit);
}

template <std::size_t N>
std::vector<std::string_view> to_vector(const std::array<std::string_view, N>& a) {
  return {a.begin(), a.end()};
}

std::string list_text(const std::vector<std::string>& items) {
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
  explicit case_reader(case_settings& out) : m_out(out) {}

  void read(const yaml_value& root) {
    const yaml_map top = root.as_map({"name", "description", "epoch", "orbit", "spacecraft", "forces", "environment",
                                      "propagation", "analyses", "output"},
                                     "a map of case settings (name, epoch, orbit, analyses, ...)");
    m_out.name = top.require("name", "a case name, e.g. 'name: Two-body demonstration'").as_nonempty_text("a case name");
    if (auto d = top.find("description")) m_out.description = d->is_null() ? "" : d->as_text("a free text");
    // The epoch may be left out when the orbit is a TLE: the element epoch is then the start.
    const auto epoch_value = top.find("epoch");
    if (epoch_value) read_epoch(*epoch_value);
    read_orbit(top.require("orbit", "an orbit: one of keplerian, circular, cartesian or tle"));
    if (!epoch_value) {
      if (m_out.orbit.kind != orbit_settings::form::tle) {
        top.require("epoch", "the case epoch, e.g. 'epoch: 2005-01-01T00:00:00Z' (optional only with orbit.tle)");
      }
      m_out.start = tle_epoch(m_out.orbit.tle_set);
      note_default("epoch", m_out.start.to_iso8601(time_scale::utc, 6) + ", the TLE epoch");
    }
    read_propagation(top.find("propagation"));
    // The spacecraft and the forces matter only to the numerical propagator: with any other they
    // are an error, and their defaults are recorded only for it.
    const bool numerical = m_out.propagation.propagator == propagator_kind::numerical;
    // The torque analyses use the spacecraft too: with them, spacecraft: goes with any
    // propagator (its cannonball keys still only with numerical; read_spacecraft checks them).
    m_torques = lists_analysis_where(top.find("analyses"), &analysis_info::uses_spacecraft_model);
    m_space_weather_analysis = lists_analysis_where(top.find("analyses"), &analysis_info::reads_f107_ap);
    struct numerical_section {
      std::string_view name, what, or_else;
      bool used_otherwise;  ///< another use allows the section with any propagator
    };
    for (const numerical_section& s :
         {numerical_section{"spacecraft", "spacecraft properties are",
                            ", or an analysis that uses it: disturbance_torques or actuator_sizing", m_torques},
          numerical_section{"forces", "forces are", "", false}}) {
      if (auto given = top.find(s.name); given && !numerical && !s.used_otherwise) {
        given->fail(std::string(s.what) + " used only by propagator: numerical, but " + propagator_text(),
                    "propagation.propagator: numerical (or no " + std::string(s.name) + " section)" +
                        std::string(s.or_else));
      }
    }
    m_notes = numerical || m_torques;
    read_spacecraft(top.find("spacecraft"));
    m_notes = numerical;
    read_forces(top.find("forces"));
    // The environment's defaults are recorded when something uses it (drag, the torque analyses).
    m_notes = (numerical && m_out.forces.drag.enabled) || m_torques;
    read_environment(top.find("environment"));
    m_notes = true;
    read_analyses(top.require("analyses", "a list of analyses, e.g. 'analyses: [propagate]'"));
    read_output(top.find("output"));
  }

 private:
  void note_default(const std::string& key, const std::string& value) {
    if (m_notes) m_out.defaults_applied.push_back(key + " = " + value + " (default)");
  }

  /// "propagation.propagator is kepler (at x.yaml:8:15)" or "... is kepler (the default)".
  std::string propagator_text() const {
    return "propagation.propagator is " + std::string(to_string(m_out.propagation.propagator)) +
           (m_propagator_at.empty() ? " (the default)" : " (at " + m_propagator_at + ")");
  }

  /// Throws unless `v` is absent or the propagator is numerical (`v` is an option of it only).
  void require_numerical(const std::optional<yaml_value>& v) const {
    if (!v || m_out.propagation.propagator == propagator_kind::numerical) return;
    const std::string name = v->key().substr(v->key().rfind('.') + 1);
    v->fail("value '" + v->written() + "' is used only by propagator: numerical, but " + propagator_text(),
            "propagation.propagator: numerical (or no " + name + ")");
  }

  /// true/false (as yaml_value::as_bool), or nullopt for a map (read by the caller).
  static std::optional<bool> switch_or_map(const yaml_value& v, std::string_view expected) {
    if (v.node().IsMap()) return std::nullopt;
    return v.as_bool(expected);
  }

  /// An optional boolean `<map key>.<name>`, or `fallback` (recorded as a default).
  bool optional_bool(const std::optional<yaml_map>& map, const std::string& key, std::string_view name, bool fallback) {
    if (auto v = entry(map, name)) return v->as_bool();
    note_default(key + "." + std::string(name), fallback ? "true" : "false");
    return fallback;
  }

  /// An integer (its range is validate()'s); `expected` says which (and why).
  static int read_integer(const yaml_value& v, const std::string& expected) {
    const std::string text = v.as_text(expected);
    double x = 0.0;
    try {
      x = parse_quantity(text, dimension::dimensionless);
    } catch (const invalid_input&) {
      v.fail("value '" + text + "' is not an integer", expected);
    }
    if (x != std::floor(x)) v.fail("value '" + text + "' is not an integer", expected);
    // Beyond an int it cannot be held, let alone be in range.
    if (std::abs(x) > std::numeric_limits<int>::max()) v.fail("value '" + text + "' is out of range", expected);
    return static_cast<int>(x);
  }

  /// A density in kg/m^3 ("3.614e-13 kg/m^3", "3.614e-16 g/cm^3", or a plain number in kg/m^3).
  /// (quantity.hpp has no density dimension: the unit is checked as a mass per volume,
  /// `m^3 <unit>` being a mass.)
  static double read_density(const yaml_value& v) {
    const std::string expected(density_expected);
    const std::string text = v.as_text(expected);
    // The number ends at the first letter that is not an exponent's 'e' ("1e-13kg/m^3").
    std::size_t n = 0;
    for (; n < text.size(); ++n) {
      const char c = text[n];
      const bool exponent = (c == 'e' || c == 'E') && n > 0 && n + 1 < text.size() &&
                            (std::isdigit(static_cast<unsigned char>(text[n + 1])) || text[n + 1] == '+' ||
                             text[n + 1] == '-');
      if (std::isalpha(static_cast<unsigned char>(c)) && !exponent) break;
      if (static_cast<unsigned char>(c) >= 0x80) break;  // a non-ASCII unit symbol (µ)
    }
    const std::string number = text.substr(0, n);
    std::string unit = text.substr(n);
    double value = 0.0;
    try {
      value = parse_quantity(number, dimension::dimensionless);
      if (unit.find_first_not_of(" \t") != std::string::npos) value *= unit_factor("m^3 " + unit, dimension::mass);
    } catch (const invalid_input&) {
      v.fail("value '" + text + "' is not a density", expected);
    }
    return value;
  }

  /// The value of `name` in `map` (which may be absent: a section left out or left empty).
  static std::optional<yaml_value> entry(const std::optional<yaml_map>& map, std::string_view name) {
    return map ? map->find(name) : std::nullopt;
  }

  /// An optional quantity `<section>.<name>`: its value, or `fallback`, recorded as a default in
  /// `unit` (a number with `label` after it, e.g. "150 sfu", when given).
  double optional_quantity(const std::optional<yaml_map>& map, const std::string& section, std::string_view name,
                           dimension dim, std::string_view unit, double fallback, std::string_view label = {}) {
    if (auto v = entry(map, name)) return v->as_quantity(dim, unit);
    note_default(section + "." + std::string(name),
                 label.empty() ? quantity_text(fallback, dim, unit) : number_text(fallback) + " " + std::string(label));
    return fallback;
  }

  double required_quantity(const yaml_map& map, std::string_view name, dimension dim, std::string_view unit) {
    return map.require(name, std::string(describe(dim)) + ", e.g. " + std::string(example(dim))).as_quantity(dim, unit);
  }

  void read_epoch(const yaml_value& v) {
    constexpr std::string_view expected = "an ISO 8601 date and time, e.g. 2005-01-01T00:00:00Z";
    const std::string text = v.as_text(expected);
    try {
      m_out.start = epoch::parse(text);
    } catch (const invalid_input& e) {
      v.fail("value '" + text + "' is not a valid epoch (" + e.what() + ")", expected);
    }
  }

  void read_orbit(const yaml_value& v) {
    const std::string expected = "exactly one of keplerian, circular, cartesian or tle (and optionally gm)";
    const yaml_map orbit = v.as_map({"keplerian", "circular", "cartesian", "tle", "gm"}, "a map with " + expected);
    std::optional<yaml_value> form;
    orbit_settings::form kind = orbit_settings::form::keplerian;
    for (std::size_t i = 0; i < orbit.entries().size(); ++i) {
      const std::optional<orbit_settings::form> k = orbit_form_names.find(orbit.name(i));
      if (!k) continue;  // gm
      const yaml_value& entry = orbit.entries()[i];
      if (form) {
        entry.fail("a second orbit form (" + form->key() + " is given at " + form->position() + ")", expected);
      }
      form = entry;
      kind = *k;
    }
    if (!form) v.fail("no orbit form is given", expected);

    orbit_settings& o = m_out.orbit;
    o.where = form->location();
    switch (kind) {
      case orbit_settings::form::keplerian: read_keplerian(*form); break;
      case orbit_settings::form::circular: read_circular(*form); break;
      case orbit_settings::form::cartesian: read_cartesian(*form); break;
      case orbit_settings::form::tle: read_tle(*form); break;
    }
    o.gm = optional_quantity(orbit, "orbit", "gm", dimension::gravitational_parameter, gm_unit,
                             orbit_settings{}.gm);
  }

  void read_keplerian(const yaml_value& v) {
    orbit_settings& o = m_out.orbit;
    o.kind = orbit_settings::form::keplerian;
    const yaml_map m = v.as_map({"semi_major_axis", "eccentricity", "inclination", "raan", "argument_of_periapsis",
                                 "true_anomaly", "mean_anomaly"},
                                "a map of Keplerian elements (semi_major_axis, eccentricity, inclination, ...)");
    o.semi_major_axis = required_quantity(m, "semi_major_axis", dimension::length, length_unit);
    o.eccentricity = m.require("eccentricity", "a number >= 0")
                         .as_quantity(dimension::dimensionless, "");
    o.inclination = required_quantity(m, "inclination", dimension::angle, angle_unit);
    o.raan = optional_quantity(m, v.key(), "raan", dimension::angle, angle_unit, 0.0);
    o.argument_of_periapsis =
        optional_quantity(m, v.key(), "argument_of_periapsis", dimension::angle, angle_unit, 0.0);
    const auto nu = m.find("true_anomaly");
    const auto mean = m.find("mean_anomaly");
    if (nu && mean) {
      mean->fail("value '" + mean->written() + "' is given together with true_anomaly (at " + nu->position() + ")",
                 "either true_anomaly or mean_anomaly");
    }
    o.anomaly_is_mean = mean.has_value();
    o.anomaly = mean ? mean->as_quantity(dimension::angle, angle_unit)
                     : optional_quantity(m, v.key(), "true_anomaly", dimension::angle, angle_unit, 0.0);
  }

  void read_circular(const yaml_value& v) {
    orbit_settings& o = m_out.orbit;
    o.kind = orbit_settings::form::circular;
    const yaml_map m = v.as_map({"altitude", "inclination", "raan", "argument_of_latitude"},
                                "a map with altitude and inclination (and optionally raan, argument_of_latitude)");
    o.altitude = required_quantity(m, "altitude", dimension::length, length_unit);
    o.inclination = required_quantity(m, "inclination", dimension::angle, angle_unit);
    o.raan = optional_quantity(m, v.key(), "raan", dimension::angle, angle_unit, 0.0);
    o.argument_of_latitude =
        optional_quantity(m, v.key(), "argument_of_latitude", dimension::angle, angle_unit, 0.0);
  }

  void read_cartesian(const yaml_value& v) {
    orbit_settings& o = m_out.orbit;
    o.kind = orbit_settings::form::cartesian;
    const yaml_map m = v.as_map({"position", "velocity", "frame"}, "a map with position, velocity (and optionally frame)");
    const std::string vec_expected = "a list of 3 values";
    o.position = m.require("position", vec_expected + ", e.g. [6878.137 km, 0 km, 0 km]")
                     .as_vec3(dimension::length, length_unit);
    o.velocity = m.require("velocity", vec_expected + ", e.g. [0 km/s, 7.6 km/s, 0 km/s]")
                     .as_vec3(dimension::velocity, velocity_unit);
    if (auto f = m.find("frame")) {
      const auto supported = rules::frame_names(rules::initial_state_frames);
      o.frame = read_frame(*f, to_vector(supported));  // validate() checks that it is supported
    } else {
      note_default(m.self().child_key("frame"), std::string(to_string(orbit_settings{}.frame)));
    }
  }

  /// orbit.tle: [line1, line2], {line1, line2, name}, or {file, catalog_number} (a TLE file of
  /// 2- or 3-line sets, relative to the case file). TLE errors name the YAML value's position,
  /// the key and the TLE's own line and columns.
  void read_tle(const yaml_value& v) {
    orbit_settings& o = m_out.orbit;
    o.kind = orbit_settings::form::tle;
    const std::string expected =
        "two TLE lines ([line1, line2] or {line1, line2, name}) or {file, catalog_number}";
    auto parse_lines = [&](const yaml_value& l1, const yaml_value& l2, const std::string& name) {
      const std::string t1 = l1.as_nonempty_text("line 1 of a TLE, 69 columns starting '1 '");
      const std::string t2 = l2.as_nonempty_text("line 2 of a TLE, 69 columns starting '2 '");
      try {
        o.tle_set = parse_tle(t1, t2, name);
      } catch (const invalid_input& e) {
        const std::string what = e.what();
        (what.rfind("TLE line 2", 0) == 0 ? l2 : l1).fail_with(what);
      }
      o.tle_source = "TLE lines at " + l1.position();
    };
    if (v.node().IsSequence()) {
      const std::vector<yaml_value> items = v.as_list(expected);
      if (items.size() != 2) v.fail("a list of " + std::to_string(items.size()) + " items", expected);
      parse_lines(items[0], items[1], "");
      return;
    }
    const yaml_map m = v.as_map({"line1", "line2", "name", "file", "catalog_number"}, expected);
    const auto file = m.find("file");
    if (!file) {
      const std::string name = m.find("name") ? m.find("name")->as_text("a satellite name") : std::string();
      if (m.find("catalog_number")) {
        m.find("catalog_number")->fail("catalog_number is given without file", "file with catalog_number, or line1 and line2");
      }
      parse_lines(m.require("line1", expected), m.require("line2", expected), name);
      return;
    }
    for (std::string_view k : {"line1", "line2", "name"}) {
      if (auto x = m.find(k)) x->fail("value '" + x->written() + "' is given together with file (at " + file->position() + ")", "either file and catalog_number, or line1 and line2");
    }
    std::string path = file->as_nonempty_text("the path of a TLE file");
    if (std::filesystem::path(path).is_relative()) {
      path = (std::filesystem::path(m_out.file).parent_path() / path).lexically_normal().string();
    }
    const yaml_value number = m.require("catalog_number", "the NORAD catalogue number of the set in the file, e.g. 25544");
    const std::string number_text = number.as_text("a NORAD catalogue number (digits or Alpha-5), e.g. 25544");
    std::int64_t wanted = 0;
    try {
      std::string padded = number_text;
      if (padded.size() < 5) padded = std::string(5 - padded.size(), '0') + padded;
      wanted = parse_alpha5(padded);
    } catch (const invalid_input&) {
      number.fail("value '" + number_text + "' is not a catalogue number", "0 to 339999, digits or Alpha-5 (e.g. A0001)");
    }
    std::vector<tle> sets;
    try {
      // A CCSDS OMM file (KVN or XML) is read as well as a TLE file.
      std::ifstream probe(path);
      std::string first;
      while (probe && first.find_first_not_of(" \t\r") == std::string::npos && std::getline(probe, first)) {
      }
      const std::size_t k = first.find_first_not_of(" \t\r");
      const bool is_omm = k != std::string::npos && (first[k] == '<' || first.compare(k, 14, "CCSDS_OMM_VERS") == 0);
      if (is_omm) {
        for (const omm& m : read_omm_file(path)) sets.push_back(m.elements);
      } else {
        sets = read_tle_file(path);
      }
    } catch (const invalid_input& e) {
      file->fail_with(e.what());
    }
    for (const tle& t : sets) {
      if (t.catalog_number == wanted) {
        o.tle_set = t;
        o.tle_source = "TLE file " + path;
        return;
      }
    }
    std::string have;
    for (std::size_t i = 0; i < sets.size() && i < 10; ++i) have += (i ? ", " : "") + std::to_string(sets[i].catalog_number);
    if (sets.size() > 10) have += ", ...";
    number.fail("value '" + number_text + "' is not in " + path + " (which holds " + std::to_string(sets.size()) +
                    " sets: " + have + ")",
                "the catalogue number of one of the file's element sets");
  }

  /// A frame name (parse_frame_id's names and aliases); `suggest` are the names offered when
  /// the name is unknown.
  frame_id read_frame(const yaml_value& v, const std::vector<std::string_view>& suggest) {
    const std::string expected = "one of " + io_detail::join_names(suggest);
    const std::string text = v.as_text("a frame name, " + expected);
    try {
      return parse_frame_id(text);
    } catch (const invalid_input&) {
      v.fail("value '" + text + "' is not a frame" + io_detail::did_you_mean(text, suggest), expected);
    }
  }

  /// A name from `names` (with a "did you mean" for anything else).
  std::string read_name(const yaml_value& v, const std::vector<std::string_view>& names, std::string_view what) {
    const std::string expected = "one of " + io_detail::join_names(names);
    const std::string text = v.as_text(expected);
    for (std::string_view n : names) {
      if (n == text) return text;
    }
    v.fail("value '" + text + "' is not " + std::string(what) + io_detail::did_you_mean(text, names), expected);
  }

  void read_propagation(const std::optional<yaml_value>& v) {
    propagation_settings& p = m_out.propagation;
    const propagation_settings defaults;
    p.where = v ? v->location() : input_location{m_out.file, 0, 0, "propagation"};
    std::optional<yaml_map> m;
    if (v && !v->is_null()) {
      m = v->as_map({"propagator", "equations", "position_tolerance", "eop", "duration", "step", "sgp4_constants",
                     "sgp4_opsmode", "events"},
                    "a map with propagator, duration and step (and for numerical: equations, position_tolerance, "
                    "events; for sgp4: sgp4_constants, sgp4_opsmode; eop)");
    }
    if (auto name = entry(m, "propagator")) {
      p.propagator = read_choice(*name, propagator_kind_names);
      m_propagator_at = name->position();
      if (p.propagator == propagator_kind::sgp4 && m_out.orbit.kind != orbit_settings::form::tle) {
        name->fail("value 'sgp4' needs mean elements, but the orbit is given as " + m_out.orbit.where.key,
                   "orbit.tle (two lines, or file and catalog_number) for propagator: sgp4");
      }
    } else {
      note_default("propagation.propagator", std::string(to_string(defaults.propagator)));
    }
    p.duration = optional_quantity(m, "propagation", "duration", dimension::time, time_unit,
                                   defaults.duration);
    p.step = optional_quantity(m, "propagation", "step", dimension::time, time_unit, defaults.step);

    // Options of the numerical propagator: an error with any other, defaults recorded only for it.
    const auto equations = entry(m, "equations");
    const auto tolerance = entry(m, "position_tolerance");
    const auto events = entry(m, "events");
    require_numerical(equations);
    require_numerical(tolerance);
    require_numerical(events);
    if (events) p.events = io_detail::read_events(*events);
    m_notes = p.propagator == propagator_kind::numerical;
    if (equations) {
      p.equations = read_choice(*equations, equations_form_names);
    } else {
      note_default("propagation.equations", std::string(to_string(defaults.equations)));
    }
    p.position_tolerance = optional_quantity(m, "propagation", "position_tolerance", dimension::length, tolerance_unit, defaults.position_tolerance);
    m_notes = true;

    // Options of the sgp4 propagator: an error with any other, defaults recorded only for it.
    const bool sgp4 = p.propagator == propagator_kind::sgp4;
    for (std::string_view option : {"sgp4_constants", "sgp4_opsmode"}) {
      if (auto x = entry(m, option); x && !sgp4) {
        x->fail("value '" + x->written() + "' is used only by propagator: sgp4, but " + propagator_text(),
                "propagation.propagator: sgp4 (or no " + std::string(option) + ")");
      }
    }
    if (auto x = entry(m, "sgp4_constants")) {
      p.sgp4_constants = read_choice(*x, sgp4_gravity_model_names);
    } else if (sgp4) {
      note_default("propagation.sgp4_constants", std::string(to_string(defaults.sgp4_constants)));
    }
    if (auto x = entry(m, "sgp4_opsmode")) {
      p.sgp4_opsmode = read_choice(*x, sgp4_opsmode_names);
    } else if (sgp4) {
      note_default("propagation.sgp4_opsmode", std::string(to_string(defaults.sgp4_opsmode)));
    }

    if (auto eop = entry(m, "eop")) {
      p.eop = eop_settings::parse(
          eop->as_nonempty_text("default, none or the path of an EOP file (CelesTrak CSV or IERS finals2000A)"));
      // A relative path is relative to the case file's folder.
      if (p.eop.source == eop_source::file) p.eop.file = case_relative(p.eop.file);
    } else {
      note_default("propagation.eop", defaults.eop.text());
    }
  }

  void read_spacecraft(const std::optional<yaml_value>& v) {
    spacecraft_settings& sc = m_out.spacecraft;
    const spacecraft_settings defaults;
    std::optional<yaml_map> m;
    if (v && !v->is_null()) {
      m = v->as_map({"mass", "drag_area", "drag_coefficient", "srp_area", "reflectivity_coefficient", "body", "surface",
                     "panels", "components", "components_inside_body", "residual_dipole"},
                    "a map of spacecraft properties (mass, drag_area, drag_coefficient, srp_area, "
                    "reflectivity_coefficient; body, surface, panels, components, residual_dipole)");
      if (m_out.propagation.propagator != propagator_kind::numerical) {
        for (std::string_view name : {"drag_area", "srp_area", "reflectivity_coefficient"}) {
          if (auto given = m->find(name)) {
            given->fail("value '" + given->written() + "' is a cannonball property used only by propagator: numerical, but " +
                            propagator_text(),
                        "propagation.propagator: numerical (or no " + std::string(name) + ")");
          }
        }
      }
    }
    const std::string key = "spacecraft";
    read_spacecraft_model(m, v);
    sc.mass = optional_quantity(m, key, "mass", dimension::mass, mass_unit, defaults.mass);
    if (!m_out.spacecraft_model.components.empty()) check_component_mass(m, sc);
    // The cannonball properties are the numerical propagator's only: their defaults are noted for it.
    const bool notes = m_notes;
    m_notes = notes && m_out.propagation.propagator == propagator_kind::numerical;
    sc.drag_area = optional_quantity(m, key, "drag_area", dimension::area, area_unit, defaults.drag_area);
    m_notes = notes;
    sc.drag_coefficient = optional_quantity(m, key, "drag_coefficient", dimension::dimensionless, "", defaults.drag_coefficient);
    m_notes = notes && m_out.propagation.propagator == propagator_kind::numerical;
    sc.srp_area = optional_quantity(m, key, "srp_area", dimension::area, area_unit, defaults.srp_area);
    sc.reflectivity_coefficient = optional_quantity(m, key, "reflectivity_coefficient", dimension::dimensionless, "", defaults.reflectivity_coefficient);
    m_notes = notes;
  }

  /// Whether `analyses` lists a torque analysis (a scalar name or a one-key map).
  /// Whether `analyses` lists an analysis whose registry row has `flag` (a scalar name or a one-key map).
  static bool lists_analysis_where(const std::optional<yaml_value>& analyses, bool analysis_info::*flag) {
    if (!analyses || !analyses->node().IsSequence()) return false;
    for (const YAML::Node& item : analyses->node()) {
      std::string name;
      if (item.IsScalar()) name = item.Scalar();
      else if (item.IsMap() && item.size() == 1 && item.begin()->first.IsScalar()) name = item.begin()->first.Scalar();
      const std::optional<std::size_t> index = analysis_index(name);
      if (index && analysis_table()[*index].*flag) return true;
    }
    return false;
  }

  /// The names of the analyses whose registry row has `flag`, e.g. "atomic_oxygen, debris".
  static std::string analyses_where(bool analysis_info::*flag) {
    std::vector<std::string_view> names;
    for (const analysis_info& a : analysis_table()) {
      if (a.*flag) names.push_back(a.name);
    }
    return io_detail::join_names(names);
  }

  /// spacecraft.mass against the sum of the components: the mass defaults to the sum, and a
  /// given mass must agree with it within 0.1 %.
  void check_component_mass(const std::optional<yaml_map>& m, spacecraft_settings& sc) {
    double total = 0.0;
    for (const mass_component& c : m_out.spacecraft_model.components) total += c.mass;
    if (!(total > 0.0)) {
      entry(m, "components")->fail("the components' total mass is 0", "components whose masses sum to more than 0 kg");
    }
    if (auto given = entry(m, "mass")) {
      if (std::abs(sc.mass - total) > 1e-3 * total) {
        given->fail("value '" + given->written() + "' differs from the components' total " + number_text(total) +
                        " kg",
                    "the sum of spacecraft.components[*].mass within 0.1 % (or no mass)");
      }
      return;
    }
    // The mass default was noted by optional_quantity: replace it by the components' sum.
    if (!m_out.defaults_applied.empty() && m_out.defaults_applied.back().rfind("spacecraft.mass = ", 0) == 0) {
      m_out.defaults_applied.pop_back();
    }
    sc.mass = total;
    note_default("spacecraft.mass", number_text(total) + " kg (the sum of the components)");
  }

  /// The surface keys of `m` (absorptivity, specular_reflectivity, diffuse_reflectivity and,
  /// when `with_cd`, drag_coefficient) over `s` (validate() checks the fractions and their sum).
  surface_properties read_surface(const yaml_map& m, surface_properties s, bool with_cd) {
    if (with_cd) {
      if (auto cd = m.find("drag_coefficient")) {
        s.drag_coefficient = cd->as_quantity(dimension::dimensionless, "");
      }
    }
    for (auto [name, field] : {std::pair{"absorptivity", &surface_properties::absorptivity},
                               std::pair{"specular_reflectivity", &surface_properties::specular_reflectivity},
                               std::pair{"diffuse_reflectivity", &surface_properties::diffuse_reflectivity}}) {
      if (auto f = m.find(name)) s.*field = f->as_quantity(dimension::dimensionless, "");
    }
    return s;
  }

  /// spacecraft.body, surface, panels, components, components_inside_body, residual_dipole.
  void read_spacecraft_model(const std::optional<yaml_map>& m, const std::optional<yaml_value>& v) {
    spacecraft_model_settings& model = m_out.spacecraft_model;
    model.where = v ? v->location() : input_location{m_out.file, 0, 0, "spacecraft"};
    const double cd = [&] {
      if (auto c = entry(m, "drag_coefficient")) return c->as_quantity(dimension::dimensionless, "");
      return spacecraft_settings{}.drag_coefficient;
    }();
    if (auto body = entry(m, "body")) {
      const yaml_map b = body->as_map({"box", "corner"}, "a map {box: [x, y, z]} (and optionally corner: [x, y, z], the "
                                                          "box's minimum corner in body axes, default the origin)");
      model.has_body = true;
      model.body_size = b.require("box", "a list of 3 lengths > 0, e.g. [46.8 cm, 46.8 cm, 68.0 cm]")
                            .as_vec3(dimension::length, "m");
      if (auto c = b.find("corner")) model.body_corner = c->as_vec3(dimension::length, "m");
    }
    surface_properties surface;
    surface.drag_coefficient = cd;
    if (auto s = entry(m, "surface")) {
      surface = read_surface(s->as_map({"absorptivity", "specular_reflectivity", "diffuse_reflectivity"},
                                       "a map of optical fractions (absorptivity, specular_reflectivity, "
                                       "diffuse_reflectivity) summing to 1"),
                             surface, false);
    } else if (m && (model.has_body || entry(m, "panels"))) {
      note_default("spacecraft.surface", "{absorptivity: 1, specular_reflectivity: 0, diffuse_reflectivity: 0} (black)");
    }
    model.surface = surface;
    if (auto panels = entry(m, "panels")) {
      for (const yaml_value& item : panels->as_list("a list of panels {area, normal, centre, ...}")) {
        const yaml_map p = item.as_map({"area", "normal", "centre", "drag_coefficient", "absorptivity",
                                        "specular_reflectivity", "diffuse_reflectivity"},
                                       "a panel {area, normal, centre} (and optionally drag_coefficient and optical "
                                       "fractions; the others come from spacecraft.surface)");
        const double area = p.require("area", "an area >= 0, e.g. 0.25 m^2").as_quantity(dimension::area, area_unit);
        const yaml_value n = p.require("normal", "the outward normal, a list of 3 numbers, e.g. [1, 0, 0]");
        const vec3 normal = n.as_vec3(dimension::dimensionless, "");
        if (!(normal.norm() > 0.0)) n.fail("value '" + n.written() + "' is a zero vector", "a non-zero outward normal");
        const vec3 centre = p.require("centre", "a position, a list of 3 lengths, e.g. [23.4 cm, 0 cm, 34 cm]")
                                .as_vec3(dimension::length, "m");
        model.panels.push_back(panel_as_read(area, normal, centre, read_surface(p, surface, true)));
      }
    }
    if (auto components = entry(m, "components")) {
      for (const yaml_value& item : components->as_list("a list of mass components {name, kind, mass, ...}")) {
        model.components.push_back(read_component(item));
      }
    }
    if (auto inside = entry(m, "components_inside_body")) model.components_inside_body = inside->as_bool();
    if (auto dipole = entry(m, "residual_dipole")) {
      model.residual_dipole = dipole->as_vec3(dimension::dipole, "A m^2");
    } else if (m_torques) {
      note_default("spacecraft.residual_dipole", "[0, 0, 0] A m^2");
    }
    // The components must fit the body box (when both are given and the check is on).
    if (model.has_body && model.components_inside_body && !model.components.empty()) {
      const vec3 lo = model.body_corner, hi = model.body_corner + model.body_size;
      const std::vector<yaml_value> items = entry(m, "components")->as_list("");
      for (std::size_t i = 0; i < model.components.size(); ++i) {
        const mass_component& c = model.components[i];
        const vec3 a = c.bounds_min(), b = c.bounds_max();
        if ((a.array() < lo.array() - 1e-9).any() || (b.array() > hi.array() + 1e-9).any()) {
          items[i].fail("component '" + c.name + "' spans [" + vec_cm(a) + "] to [" + vec_cm(b) +
                            "] cm, outside the body box [" + vec_cm(lo) + "] to [" + vec_cm(hi) + "] cm",
                        "a component inside spacecraft.body (or components_inside_body: false)");
        }
      }
    }
  }

  /// A panel as read: make_panel's unit normal, the values as given (validate() checks them at
  /// their positions; make_panel would check them here, without).
  static panel panel_as_read(double area, const vec3& normal, const vec3& centre, const surface_properties& surface) {
    panel p = make_panel(0.0, normal, centre, surface_properties{});
    p.area = area;
    p.drag_coefficient = surface.drag_coefficient;
    p.absorptivity = surface.absorptivity;
    p.specular_reflectivity = surface.specular_reflectivity;
    p.diffuse_reflectivity = surface.diffuse_reflectivity;
    return p;
  }

  static std::string vec_cm(const vec3& v) {
    return number_text(v.x() * 100.0) + ", " + number_text(v.y() * 100.0) + ", " +
           number_text(v.z() * 100.0);
  }

  /// One spacecraft.components entry, its values as given: the component factories
  /// (mass_component.hpp) give the shape and frame, validate() checks the values at their positions.
  mass_component read_component(const yaml_value& item) {
    const std::string expected = "a component {name, kind: solid_box | box_shell | point_mass | cylinder_shell, mass, "
                                 "and box + centre (or corner), or radius + length + axis + centre}";
    const yaml_map c = item.as_map({"name", "kind", "mass", "box", "centre", "corner", "radius", "length", "axis"}, expected);
    const std::string name = c.require("name", "a component name, e.g. reaction wheel").as_nonempty_text("a component name");
    const component_shape shape = read_choice(c.require("kind", component_shape_names.one_of()), component_shape_names);
    const std::string kind(to_string(shape));
    const double mass = c.require("mass", "a mass >= 0, e.g. 5.9 kg").as_quantity(dimension::mass, mass_unit);
    const auto centre = c.find("centre");
    const auto corner = c.find("corner");
    if (centre && corner) {
      corner->fail("value '" + corner->written() + "' is given together with centre (at " + centre->position() + ")",
                   "either centre or corner");
    }
    auto allow_only = [&](std::initializer_list<std::string_view> keys) {
      for (std::size_t i = 0; i < c.entries().size(); ++i) {
        bool ok = false;
        for (std::string_view k : keys) ok = ok || c.name(i) == k;
        if (!ok) {
          c.entries()[i].fail("key '" + c.name(i) + "' is not used by kind " + kind,
                              "for kind " + kind + ": " + [&] {
                                std::string s;
                                for (std::string_view k : keys) s += (s.empty() ? "" : ", ") + std::string(k);
                                return s;
                              }());
        }
      }
    };
    const std::string_view position_key = corner ? "corner" : "centre";
    if (shape == component_shape::point_mass) {
      allow_only({"name", "kind", "mass", "centre"});
      mass_component k = point_mass(name, 0.0, c.require("centre", "a position [x, y, z]").as_vec3(dimension::length, "m"));
      k.mass = mass;
      return k;
    }
    if (shape == component_shape::cylinder_shell) {
      allow_only({"name", "kind", "mass", "radius", "length", "axis", "centre"});
      const double radius = c.require("radius", "a length >= 0, e.g. 5 cm").as_quantity(dimension::length, "m");
      const double length = c.require("length", "a length >= 0, e.g. 20 cm").as_quantity(dimension::length, "m");
      const yaml_value a = c.require("axis", "the cylinder axis, a list of 3 numbers, e.g. [0, 0, 1]");
      const vec3 axis = a.as_vec3(dimension::dimensionless, "");
      if (!(axis.norm() > 0.0)) a.fail("value '" + a.written() + "' is a zero vector", "a non-zero axis");
      // The cylinder's frame from its axis; the values as given.
      mass_component k = cylinder_shell(name, 0.0, 0.0, 0.0,
                                        c.require("centre", "a position [x, y, z]").as_vec3(dimension::length, "m"), axis);
      k.mass = mass;
      k.radius = radius;
      k.length = length;
      return k;
    }
    allow_only({"name", "kind", "mass", "box", position_key});
    const vec3 size = c.require("box", "a list of 3 lengths >= 0, e.g. [20 cm, 12 cm, 20 cm]")
                          .as_vec3(dimension::length, "m");
    const vec3 where = c.require(position_key, "a position [x, y, z] (centre, or corner: the minimum corner)")
                           .as_vec3(dimension::length, "m");
    const vec3 box_centre = corner ? vec3(where + 0.5 * size) : where;
    mass_component k = solid_box(name, 0.0, vec3::Zero(), box_centre);
    k.shape = shape;
    k.mass = mass;
    k.size = size;
    return k;
  }

  void read_forces(const std::optional<yaml_value>& v) {
    force_settings& f = m_out.forces;
    const force_settings defaults;
    std::optional<yaml_map> m;
    if (v && !v->is_null()) {
      m = v->as_map({"gravity", "drag", "srp", "third_body", "relativity", "ephemeris"},
                    "a map of forces (gravity, drag, srp, third_body, relativity, ephemeris)");
    }
    read_gravity(entry(m, "gravity"));
    read_drag(entry(m, "drag"));
    read_srp(entry(m, "srp"));
    if (auto bodies = entry(m, "third_body")) {
      const std::vector<yaml_value> items = bodies->as_list("a list of third bodies, e.g. [sun, moon]");
      for (std::size_t i = 0; i < items.size(); ++i) {
        const third_body_id body = read_choice(items[i], third_body_names);
        for (std::size_t j = 0; j < i; ++j) {
          if (f.third_bodies[j] == body) {
            items[i].fail("value '" + std::string(to_string(body)) + "' repeats third_body[" + std::to_string(j) +
                              "] (at " + items[j].position() + ")",
                          "each body at most once");
          }
        }
        f.third_bodies.push_back(body);
      }
    } else {
      note_default("forces.third_body", "[]");
    }
    f.relativity = optional_bool(m, "forces", "relativity", defaults.relativity);
    read_ephemeris(entry(m, "ephemeris"));
  }

  void read_gravity(const std::optional<yaml_value>& v) {
    gravity_settings& g = m_out.forces.gravity;
    const gravity_settings defaults;
    const std::string key = "forces.gravity";
    std::optional<yaml_map> m;
    if (v && !v->is_null()) {
      m = v->as_map({"model", "file", "degree", "order"},
                    "a map with model or file (and degree, order), e.g. {model: egm96, degree: 8, order: 8} or "
                    "{file: my_field.gfc, degree: 8, order: 8}");
      g.where = v->location();
    }
    const auto file = entry(m, "file");
    const auto model = entry(m, "model");
    if (model) g.model = read_choice(*model, gravity_model_names);
    if (model && file && g.model != gravity_model_kind::file) {
      file->fail("value '" + file->written() + "' is given together with model " + model->written() + " (at " +
                     model->position() + ")",
                 "either model (a shipped field) or file (an ICGEM .gfc file; model file or no model)");
    }
    if (model && !file && g.model == gravity_model_kind::file) {
      model->fail("value 'file' is given without forces.gravity.file", "file: <path of an ICGEM .gfc file>");
    }
    if (file) {
      // An ICGEM file, relative to the case file's folder; validate() reads its header.
      g.model = gravity_model_kind::file;
      g.file = case_relative(file->as_nonempty_text("the path of an ICGEM .gfc gravity-field file"));
    } else if (!model) {
      note_default(key + ".model", std::string(to_string(defaults.model)));
    }
    const rules::gravity_model_rule& rule = rules::find_gravity_model(g.model);
    const auto degree = entry(m, "degree");
    const auto order = entry(m, "order");
    if (!rule.has_degree) {
      // GM only: no degree or order (validate() reports them when the case gives them).
      g.degree = 0;
      g.order = 0;
      return;
    }
    if (degree) {
      g.degree = read_integer(*degree, rules::degree_expected(rule));
    } else {
      g.degree = defaults.degree;
      note_default(key + ".degree", std::to_string(g.degree));
    }
    if (order) {
      const std::string expected = rules::order_expected(rule, g.degree);
      g.order = read_integer(*order, expected);
    } else {
      g.order = defaults.order;
      note_default(key + ".order", std::to_string(g.order));
    }
  }

  void read_drag(const std::optional<yaml_value>& v) {
    const std::string key = "forces.drag";
    const std::string expected = "true or false (the atmosphere is environment.atmosphere, e.g. environment: "
                                 "{atmosphere: nrlmsise00})";
    if (!v) {
      note_default(key, "false");
      return;
    }
    if (auto on = switch_or_map(*v, expected)) {
      m_out.forces.drag.enabled = *on;
      return;
    }
    // The map form {atmosphere: ..., its parameters} moved to the environment section.
    v->fail("value '" + v->written() + "' is a map: the atmosphere and its parameters are given in the environment "
            "section (cases/README.md)", expected);
  }

  /// The case's `environment:` section: the atmosphere model, its parameters, the space weather.
  void read_environment(const std::optional<yaml_value>& v) {
    environment_settings& env = m_out.environment;
    atmosphere_settings& d = env.atmosphere;
    const atmosphere_settings defaults;
    const std::string key = "environment";
    env.where = v ? v->location() : input_location{m_out.file, 0, 0, key};
    std::optional<yaml_map> m;
    if (v && !v->is_null()) {
      m = v->as_map({"atmosphere", "rho0", "h0", "scale_height", "harris_priester_exponent", "space_weather"},
                    "a map with atmosphere (exponential | simple_exponential (rho0, h0, scale_height) | us1976 | "
                    "harris_priester (harris_priester_exponent) | nrlmsise00 | jb2008) and space_weather");
    }
    if (auto a = entry(m, "atmosphere")) {
      d.model = read_choice(*a, atmosphere_kind_names);
      env.where = a->location();
    } else {
      note_default(key + ".atmosphere", std::string(to_string(d.model)));
    }
    const std::string model(to_string(d.model));
    // Each atmosphere's own parameters, and only those.
    struct parameter {
      std::string_view name;
      atmosphere_kind atmosphere;
    };
    for (const parameter& p : {parameter{"rho0", atmosphere_kind::simple_exponential},
                               parameter{"h0", atmosphere_kind::simple_exponential},
                               parameter{"scale_height", atmosphere_kind::simple_exponential},
                               parameter{"harris_priester_exponent", atmosphere_kind::harris_priester}}) {
      if (auto given = entry(m, p.name); given && d.model != p.atmosphere) {
        given->fail("value '" + given->written() + "' is given for atmosphere " + model,
                    std::string(p.name) + " only with atmosphere: " + std::string(to_string(p.atmosphere)));
      }
    }
    const bool uses_space_weather = atmosphere_uses_space_weather(d.model);
    if (auto w = entry(m, "space_weather")) {
      if (!uses_space_weather && !m_space_weather_analysis && d.model != atmosphere_kind::jb2008) {
        std::vector<std::string_view> users;  // the models that read indices
        for (const auto& [kind, name] : atmosphere_kind_names.entries) {
          if (atmosphere_uses_space_weather(kind)) users.push_back(name);
        }
        w->fail("value '" + w->written() + "' is given for atmosphere " + model + ", which uses no space weather",
                "space_weather only with atmosphere: " + io_detail::join_names(users) + ", or with an analysis that " +
                    "reads it: " + analyses_where(&analysis_info::reads_f107_ap) +
                    (w->node().IsMap() && w->node()["jb2008"] ? "; {jb2008: ...} only with atmosphere: jb2008" : ""));
      }
      read_space_weather(*w);
      if (d.model == atmosphere_kind::jb2008 && env.space_weather.kind != space_weather_settings::source::jb2008 &&
          !m_space_weather_analysis) {
        w->fail("value '" + w->written() + "' is a CSSI source (F10.7, Ap) given for atmosphere jb2008, which reads "
                "SOLFSMY.TXT and DTCFILE.TXT", std::string(jb2008_space_weather_expected));
      }
    } else if (uses_space_weather) {
      note_default(key + ".space_weather", "default (data/space_weather/SW-All.csv, no fallback to predictions)");
    } else if (d.model == atmosphere_kind::jb2008) {
      note_default(key + ".space_weather", m_space_weather_analysis
                                               ? "default (data/space_weather/SW-All.csv for the analyses; JB2008 "
                                                 "reads data/space_weather/SOLFSMY.TXT and DTCFILE.TXT)"
                                               : "{jb2008: default} (data/space_weather/SOLFSMY.TXT and DTCFILE.TXT)");
    }
    if (d.model == atmosphere_kind::harris_priester) {
      d.harris_priester_exponent = optional_quantity(m, key, "harris_priester_exponent", dimension::dimensionless, "", defaults.harris_priester_exponent);
      return;
    }
    if (d.model != atmosphere_kind::simple_exponential) return;
    const std::string needed = " for atmosphere simple_exponential, e.g. ";
    d.rho0 = read_density(m->require("rho0", "a density > 0" + needed + "3.614e-13 kg/m^3"));
    d.h0 = m->require("h0", "a height >= 0" + needed + "700 km")
               .as_quantity(dimension::length, length_unit);
    d.scale_height = m->require("scale_height", "a length > 0" + needed + "88.667 km")
                         .as_quantity(dimension::length, length_unit);
  }

  /// A path as written, relative to the case file's folder unless absolute.
  std::string case_relative(const std::string& written) const {
    const std::filesystem::path path(written);
    if (!path.is_relative()) return written;
    return (std::filesystem::path(m_out.file).parent_path() / path).lexically_normal().string();
  }

  /// A data file as written: default (the shipped one, kept as the word), or a path (case_relative).
  std::string data_file(const std::string& written) const {
    return is_shipped_file(written) ? written : case_relative(written);
  }

  /// environment.space_weather: default | a file path | {file: ..., fallback_to_predictions,
  /// predicted_ap} | {constant: {f107, f107a, ap}} | {monthly_f107: {year: [12 values]}, ap}.
  void read_space_weather(const yaml_value& v) {
    space_weather_settings& w = m_out.environment.space_weather;
    using source = space_weather_settings::source;
    const std::string expected =
        "default, the path of a space-weather file (SW-All.csv or SpaceWeather-All v1.2 text), {file: <path>, "
        "fallback_to_predictions: true, predicted_ap: 15}, {constant: {f107: 150, f107a: 150, ap: 15}} or "
        "{monthly_f107: {2005: [12 values], ...}, ap: 15}, or for atmosphere jb2008 " +
        std::string(jb2008_space_weather_expected);
    if (!v.node().IsMap()) {
      w.kind = source::file;
      w.file = data_file(v.as_nonempty_text(expected));
      return;
    }
    const yaml_map m = v.as_map({"file", "fallback_to_predictions", "predicted_ap", "constant", "monthly_f107", "ap",
                                 "jb2008"},
                                expected);
    std::optional<yaml_value> form;
    source kind = source::file;
    for (const auto& [k, name] : space_weather_source_names.entries) {
      if (auto given = m.find(name)) {
        if (form) given->fail("a second space-weather source (" + form->key() + " is given at " + form->position() + ")", expected);
        form = given;
        kind = k;
      }
    }
    if (!form) v.fail("no space-weather source is given", expected);
    const std::string name(space_weather_source_names.to_string(kind));
    // Keys that belong to one form only.
    struct option {
      std::string_view name;
      source form;
    };
    for (const option& o : {option{"fallback_to_predictions", source::file}, option{"predicted_ap", source::file},
                            option{"ap", source::monthly_table}}) {
      if (auto given = m.find(o.name); given && kind != o.form) {
        given->fail("value '" + given->written() + "' is given with " + name,
                    std::string(o.name) + " only with " + std::string(space_weather_source_names.to_string(o.form)));
      }
    }
    const std::string key = v.key();
    if (kind == source::jb2008) {
      read_jb2008_space_weather(*form);
      return;
    }
    if (kind == source::file) {
      w.kind = source::file;
      w.file = data_file(form->as_nonempty_text("default or the path of a space-weather file"));
      if (auto f = m.find("fallback_to_predictions")) {
        w.fallback_to_predictions = f->as_bool();
      } else {
        note_default(key + ".fallback_to_predictions", "false");
      }
      if (auto ap = m.find("predicted_ap")) {
        if (!w.fallback_to_predictions) {
          ap->fail("value '" + ap->written() + "' is given without the fallback to predictions",
                   "predicted_ap only with fallback_to_predictions: true");
        }
        w.predicted_ap = ap->as_quantity(dimension::dimensionless, "");
      }
      return;
    }
    if (kind == source::constant) {
      w.kind = source::constant;
      const yaml_map c = form->as_map({"f107", "f107a", "ap"}, "a map {f107: 150, f107a: 150, ap: 15}");
      const space_weather_settings defaults;
      const std::optional<yaml_map> cm = c;
      w.f107 = optional_quantity(cm, form->key(), "f107", dimension::dimensionless, "", defaults.f107, "sfu");
      w.f107a = optional_quantity(cm, form->key(), "f107a", dimension::dimensionless, "", defaults.f107a, "sfu");
      w.ap = optional_quantity(cm, form->key(), "ap", dimension::dimensionless, "", defaults.ap);
      return;
    }
    w.kind = source::monthly_table;
    const yaml_map years = form->as_any_map("a map of years to 12 monthly mean F10.7 values, e.g. {2005: [102, 97, ...]}");
    if (years.entries().empty()) form->fail("value '" + form->written() + "' has no years", "at least one year of 12 values");
    int previous = 0;
    for (std::size_t i = 0; i < years.entries().size(); ++i) {
      const yaml_value& row = years.entries()[i];
      const std::string& year_text = years.name(i);
      int year = 0;
      try {
        std::size_t used = 0;
        year = std::stoi(year_text, &used);
        if (used != year_text.size()) throw std::invalid_argument(year_text);
      } catch (const std::exception&) {
        row.fail("year '" + year_text + "' is not a year", "an integer year, e.g. 2005");
      }
      if (i > 0 && year != previous + 1) {
        row.fail("year " + year_text + " does not follow " + std::to_string(previous), "consecutive years in order");
      }
      previous = year;
      const std::vector<yaml_value> values = row.as_list("a list of 12 monthly mean F10.7 values [sfu], January first");
      if (values.size() != 12) {
        row.fail("value '" + row.written() + "' has " + std::to_string(values.size()) + " values",
                 "12 monthly mean F10.7 values [sfu], January first");
      }
      std::array<double, 12> f107{};
      for (std::size_t k = 0; k < 12; ++k) f107[k] = values[k].as_quantity(dimension::dimensionless, "");
      w.monthly_f107[year] = f107;
    }
    w.ap = optional_quantity(m, key, "ap", dimension::dimensionless, "",
                             space_weather_settings{}.ap);
  }

  /// What environment.space_weather may be for atmosphere jb2008.
  static constexpr std::string_view jb2008_space_weather_expected =
      "{jb2008: default}, {jb2008: {solfsmy: <path>, dtcfile: <path>}} (each default or a path relative to the case "
      "file) or {jb2008: {constant: {f10: 150, s10: 140, m10: 145, y10: 130, f10b, s10b, m10b, y10b, dstdtc: 0}}}";

  /// environment.space_weather.jb2008: default | {solfsmy, dtcfile} | {constant: {JB2008 indices}}.
  void read_jb2008_space_weather(const yaml_value& v) {
    space_weather_settings& w = m_out.environment.space_weather;
    const atmosphere_kind model = m_out.environment.atmosphere.model;
    const std::string expected(jb2008_space_weather_expected);
    if (model != atmosphere_kind::jb2008) {
      v.fail("value '" + v.written() + "' is given for atmosphere " + std::string(to_string(model)),
             "space_weather: {jb2008: ...} only with atmosphere: jb2008");
    }
    if (m_space_weather_analysis) {
      v.fail("value '" + v.written() + "' is given with an analysis that reads F10.7 and Ap from space_weather (" +
                 analyses_where(&analysis_info::reads_f107_ap) + ")",
             "a CSSI source (default, a file, {constant: {f107, f107a, ap}} or {monthly_f107: ...}); JB2008 then "
             "reads the shipped SOLFSMY.TXT and DTCFILE.TXT");
    }
    w.kind = space_weather_settings::source::jb2008;
    const std::string key = v.key();
    if (!v.node().IsMap()) {
      const std::string text = v.as_nonempty_text(expected);
      if (!is_shipped_file(text)) v.fail("value '" + text + "' is not default", expected);
      return;
    }
    const yaml_map m = v.as_map({"solfsmy", "dtcfile", "constant"}, expected);
    if (auto c = m.find("constant")) {
      for (std::string_view name : {"solfsmy", "dtcfile"}) {
        if (auto f = m.find(name)) {
          f->fail("value '" + f->written() + "' is given with constant (at " + c->position() + ")",
                  "either the files or constant indices");
        }
      }
      w.jb2008_constant = read_jb2008_indices(*c);
      return;
    }
    struct file {
      std::string_view name, shipped;
      std::string space_weather_settings::*path;
    };
    for (const file& f : {file{"solfsmy", "SOLFSMY.TXT", &space_weather_settings::jb2008_solfsmy},
                          file{"dtcfile", "DTCFILE.TXT", &space_weather_settings::jb2008_dtcfile}}) {
      if (auto given = m.find(f.name)) {
        w.*f.path = data_file(given->as_nonempty_text("default or the path of a " + std::string(f.shipped) + " file"));
      } else {
        w.*f.path = shipped_file_word;
        note_default(key + "." + std::string(f.name), "default (data/space_weather/" + std::string(f.shipped) + ")");
      }
    }
  }

  /// space_weather.jb2008.constant: the daily F10, S10, M10, Y10 (required), their 81-day means
  /// (default: the daily value) and dTc (default 0 K).
  jb2008_indices read_jb2008_indices(const yaml_value& v) {
    const yaml_map c = v.as_map({"f10", "f10b", "s10", "s10b", "m10", "m10b", "y10", "y10b", "dstdtc"},
                                "a map {f10: 150, s10: 140, m10: 145, y10: 130} and optionally f10b, s10b, m10b, "
                                "y10b (81-day means, default the daily value) and dstdtc (default 0 K)");
    const std::optional<yaml_map> cm = c;
    const std::string key = v.key();
    jb2008_indices x;
    struct index {
      std::string_view daily, mean, what;
      double jb2008_indices::*value, jb2008_indices::*centred;
    };
    for (const index& i : {index{"f10", "f10b", "F10.7", &jb2008_indices::f10, &jb2008_indices::f10b},
                           index{"s10", "s10b", "S10.7 (EUV 26-34 nm)", &jb2008_indices::s10, &jb2008_indices::s10b},
                           index{"m10", "m10b", "M10.7 (Mg II)", &jb2008_indices::m10, &jb2008_indices::m10b},
                           index{"y10", "y10b", "Y10.7 (X-ray and Lyman-alpha)", &jb2008_indices::y10,
                                 &jb2008_indices::y10b}}) {
      x.*i.value = c.require(i.daily, std::string(i.what) + " [sfu] in (0, 1000], e.g. 150")
                       .as_quantity(dimension::dimensionless, "");
      x.*i.centred = optional_quantity(cm, key, i.mean, dimension::dimensionless, "", x.*i.value, "sfu");
    }
    x.dstdtc = optional_quantity(cm, key, "dstdtc", dimension::dimensionless, "", 0.0, "K");
    return x;
  }

  void read_srp(const std::optional<yaml_value>& v) {
    srp_settings& r = m_out.forces.srp;
    const srp_settings defaults;
    const std::string key = "forces.srp";
    const std::string expected = "true, false or a map {shadow: none | cylindrical | conical, moon_shadow: true | false, "
                                 "solar_pressure: 4.56e-6 N/m^2 (or solar_irradiance: 1361 W/m^2), earth_radius: "
                                 "6378.137 km}";
    if (!v) {
      note_default(key, "false");
      return;
    }
    std::optional<yaml_map> m;
    if (auto on = switch_or_map(*v, expected)) {
      r.enabled = *on;
      if (!r.enabled) return;
    } else {
      r.enabled = true;
      m = v->as_map({"shadow", "moon_shadow", "solar_pressure", "solar_irradiance", "earth_radius"}, expected);
    }
    if (auto shadow = entry(m, "shadow")) {
      r.shadow = read_choice(*shadow, shadow_model_names);
    } else {
      note_default(key + ".shadow", std::string(to_string(defaults.shadow)));
    }
    r.moon_shadow = optional_bool(m, key, "moon_shadow", defaults.moon_shadow);
    // The pressure at 1 au, or the irradiance it is (P = S / c): one of the two.
    const auto pressure = entry(m, "solar_pressure");
    if (const auto irradiance = entry(m, "solar_irradiance")) {
      if (pressure) {
        irradiance->fail("value '" + irradiance->written() + "' is given with solar_pressure (at " + pressure->position() +
                             ")",
                         "either solar_pressure [N/m^2] or solar_irradiance [W/m^2] (the pressure is the irradiance / c)");
      }
      r.solar_pressure =
          irradiance->as_quantity(dimension::irradiance, "W/m^2") / constants::speed_of_light;
    } else if (pressure) {
      r.solar_pressure = pressure->as_quantity(dimension::pressure, "N/m^2");
    } else {
      note_default(key + ".solar_pressure",
                   quantity_text(defaults.solar_pressure, dimension::pressure, "N/m^2") + " (1361 W/m^2 / c)");
    }
    r.earth_radius = optional_quantity(m, key, "earth_radius", dimension::length, length_unit,
                                       defaults.earth_radius);
  }

  /// forces.ephemeris: de421 (default) | analytic | {file: <path>} (relative to the case file).
  void read_ephemeris(const std::optional<yaml_value>& v) {
    ephemeris_settings& e = m_out.forces.ephemeris;
    const std::string expected = "de421 (the shipped DE421 extract, 2000-2050), analytic, or {file: <path>} (a JPL SPK "
                                 "file in the shipped format, e.g. a DE440 extract)";
    if (!v) {
      e.where = input_location{m_out.file, 0, 0, "forces.ephemeris"};  // run-time errors name the case
      note_default("forces.ephemeris", "de421");
      return;
    }
    e.where = v->location();
    if (!v->node().IsMap()) {
      const std::string text = v->as_text(expected);
      const auto named = named_ephemeris_names.find(text);
      if (!named) v->fail(named_ephemeris_names.unknown(text), expected);
      e.source = *named;
      return;
    }
    const yaml_map m = v->as_map({"file"}, expected);
    const yaml_value file = m.require("file", "the path of a JPL SPK file, e.g. {file: de440_2020_2030.bsp}");
    e.source = ephemeris_source::file;
    e.file = case_relative(file.as_nonempty_text("the path of a JPL SPK file"));
    e.where = file.location();
  }

  void read_analyses(const yaml_value& v) {
    constexpr std::string_view expected = "a non-empty list of analyses, e.g. [propagate]";
    const std::vector<yaml_value> items = v.as_list(expected);
    if (items.empty()) v.fail("value '" + v.written() + "' is empty", expected);
    std::vector<std::string_view> types;
    for (const analysis_info& info : analysis_table()) types.push_back(info.name);
    for (const yaml_value& item : items) {
      analysis_settings a;
      a.where = item.location();
      std::optional<yaml_value> parameters;
      std::string type;
      if (item.node().IsScalar()) {
        type = read_name(item, types, "a known analysis");
      } else {
        const std::string item_expected = "an analysis name, or a map with one key (the analysis name) whose value is "
                                          "a map of parameters, e.g. 'propagate: {frames: [gcrf]}'";
        if (!item.node().IsMap()) item.fail_type(item_expected);
        const yaml_map m = item.as_map(types, item_expected);
        if (m.entries().size() != 1) {
          item.fail("value '" + item.written() + "' has " + std::to_string(m.entries().size()) + " keys", item_expected);
        }
        type = m.name(0);
        parameters = m.entries().front();
      }
      const std::string parameters_key = item.key() + "." + type;
      m_analysis_item = &item;
      a.parameters = default_analysis_parameters(*analysis_index(type));
      if (analysis_info_of(a.parameters).uses_spacecraft_model && !m_out.spacecraft_model.has_body &&
          m_out.spacecraft_model.panels.empty() && std::holds_alternative<disturbance_torques_settings>(a.parameters)) {
        item.fail("analysis disturbance_torques needs the spacecraft's geometry, but the case gives none",
                  "spacecraft.body: {box: [x, y, z]} or spacecraft.panels");
      }
      if (std::holds_alternative<actuator_sizing_settings>(a.parameters)) {
        bool after_torques = false;
        for (const analysis_settings& earlier : m_out.analyses) {
          after_torques = after_torques || std::holds_alternative<disturbance_torques_settings>(earlier.parameters);
        }
        if (!after_torques) {
          item.fail("analysis actuator_sizing sizes the actuators from the torques of an earlier analysis, but none is "
                    "listed before it",
                    "a disturbance_torques analysis earlier in analyses:");
        }
      }
      // One reader per analysis settings type: a missing overload fails to compile.
      std::visit([&](auto& settings) { read_parameters(settings, parameters, parameters_key); }, a.parameters);
      m_out.analyses.push_back(std::move(a));
    }
  }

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

  /// A list of quantities of one dimension (each as in as_quantity).
  static std::vector<double> read_quantities(const yaml_value& v, dimension dim, std::string_view unit,
                                             std::string_view expected) {
    std::vector<double> out;
    for (const yaml_value& item : v.as_list(expected)) out.push_back(item.as_quantity(dim, unit));
    if (out.empty()) v.fail("value '" + v.written() + "' is empty", expected);
    return out;
  }

  /// atomic_oxygen: {material, years: 2005-2009 | 2005, step, surface: ram | <local frame>,
  /// normal, thermal, reference: {depths: [...], source}}.
  atomic_oxygen_analysis_settings read_atomic_oxygen(const std::optional<yaml_value>& v, const std::string& key) {
    atomic_oxygen_analysis_settings s;
    std::optional<yaml_map> m;
    if (v && !v->is_null()) {
      m = v->as_map({"material", "years", "step", "surface", "normal", "thermal", "reference"},
                    "a map of parameters (material, years, step, surface, normal, thermal, reference) or nothing");
    }
    if (auto material = entry(m, "material")) {
      s.material = material->as_nonempty_text("a material key of data/environment/erosion_yields.csv, e.g. kapton_h");
      const erosion_material_table table = erosion_material_table::load_default();
      if (!table.contains(s.material)) {
        std::vector<std::string_view> names;
        for (const auto& row : table.materials()) names.push_back(row.key);
        material->fail("value '" + s.material + "' is not a known material" + io_detail::did_you_mean(s.material, names),
                       "one of " + io_detail::join_names(names));
      }
    } else {
      note_default(key + ".material", s.material);
    }
    if (auto years = entry(m, "years")) {
      const std::string expected = "a year or a range first-last, e.g. 2005-2009 (1900 to 2100)";
      const std::string text = years->as_text(expected);
      int first = 0, last = 0;
      char dash = 0, extra = 0;
      std::istringstream in(text);
      if (!(in >> first)) years->fail("value '" + text + "' is not a year", expected);
      if (in >> dash) {
        if (dash != '-' || !(in >> last) || (in >> extra)) years->fail("value '" + text + "' is not a range of years", expected);
      } else {
        last = first;
      }
      if (first < 1900 || last > 2100 || last < first) years->fail("value '" + text + "' is out of range", expected);
      s.first_year = first;
      s.last_year = last;
    } else {
      note_default(key + ".years", "the case epoch and propagation duration");
    }
    s.step = optional_quantity(m, key, "step", dimension::time, time_unit, s.step);
    if (auto surface = entry(m, "surface")) {
      s.surface = read_choice(*surface, surface_facing_names);
    } else {
      note_default(key + ".surface", std::string(to_string(s.surface)));
    }
    if (auto normal = entry(m, "normal")) {
      if (s.surface == surface_facing::ram) {
        normal->fail("value '" + normal->written() + "' is given for surface ram", "normal only with surface: rsw, lvlh, lvlh_ccsds or vnc");
      }
      s.normal = normal->as_vec3(dimension::dimensionless, "");
      if (!(s.normal.norm() > 0.0)) normal->fail("value '" + normal->written() + "' is a zero vector", "a non-zero direction, e.g. [0, 1, 0]");
    } else if (s.surface != surface_facing::ram) {
      note_default(key + ".normal", "[0, 1, 0]");
    }
    s.thermal = optional_bool(m, key, "thermal", s.thermal);
    if (auto reference = entry(m, "reference")) {
      const yaml_map r = reference->as_map({"depths", "source"}, "a map with depths (one per year) and source");
      s.reference_depths = read_quantities(r.require("depths", "a list of erosion depths, one per year, e.g. [3.79e-3 cm]"),
                                           dimension::length, length_unit,
                                           "a list of erosion depths, one per year, e.g. [3.79e-3 cm]");
      if (auto source = r.find("source")) s.reference_source = source->as_text("a free text naming the source");
      if (s.first_year != 0 && static_cast<int>(s.reference_depths.size()) != s.last_year - s.first_year + 1) {
        reference->fail("value '" + reference->written() + "' has " + std::to_string(s.reference_depths.size()) + " depths",
                        "one depth per year of years (" + std::to_string(s.last_year - s.first_year + 1) + ")");
      }
    }
    return s;
  }

  /// meteoroids: {masses: [...], density}.
  meteoroids_analysis_settings read_meteoroids(const std::optional<yaml_value>& v, const std::string& key) {
    meteoroids_analysis_settings s;
    std::optional<yaml_map> m;
    if (v && !v->is_null()) m = v->as_map({"masses", "density"}, "a map of parameters (masses, density) or nothing");
    if (auto masses = entry(m, "masses")) {
      s.masses = read_quantities(*masses, dimension::mass, "g", "a list of masses, e.g. [1e-6 g, 1e-3 g]");
    } else {
      note_default(key + ".masses", "1e-18 g to 1 g, one per decade");
    }
    if (auto density = entry(m, "density")) {
      s.density = read_density(*density);
    } else {
      note_default(key + ".density", "2.5 g/cm^3");
    }
    return s;
  }

  /// debris: {diameters: [...], year, solar_flux, clamp_low_inclination, density}.
  debris_analysis_settings read_debris(const std::optional<yaml_value>& v, const std::string& key) {
    debris_analysis_settings s;
    std::optional<yaml_map> m;
    if (v && !v->is_null()) {
      m = v->as_map({"diameters", "year", "solar_flux", "clamp_low_inclination", "density"},
                    "a map of parameters (diameters, year, solar_flux, clamp_low_inclination, density) or nothing");
    }
    if (auto diameters = entry(m, "diameters")) {
      s.diameters = read_quantities(*diameters, dimension::length, "cm",
                                    "a list of diameters, e.g. [0.001 cm, 0.1 cm, 10 cm]");
    } else {
      note_default(key + ".diameters", "1e-3 cm to 100 cm, one per decade");
    }
    if (auto year = entry(m, "year")) {
      s.year = read_integer(*year, "a year in [1988, 2100] (NASA-91 growth laws start in 1988)");
    } else {
      note_default(key + ".year", "the case epoch's year");
    }
    if (auto flux = entry(m, "solar_flux")) {
      s.solar_flux = flux->as_quantity(dimension::dimensionless, "");
    } else {
      note_default(key + ".solar_flux", "the mean F10.7 of year - 1 from environment.space_weather");
    }
    s.clamp_low_inclination = optional_bool(m, key, "clamp_low_inclination", s.clamp_low_inclination);
    if (auto density = entry(m, "density")) {
      s.density = read_density(*density);
    } else {
      note_default(key + ".density", "2.7 g/cm^3");
    }
    return s;
  }

  /// impacts: {impact_strength, area, mission_duration, wall_thickness, particles: [{name, mass
  /// | diameter + density, speed}]}.
  impacts_analysis_settings read_impacts(const std::optional<yaml_value>& v, const std::string& key) {
    impacts_analysis_settings s;
    std::optional<yaml_map> m;
    if (v && !v->is_null()) {
      m = v->as_map({"impact_strength", "area", "mission_duration", "wall_thickness", "particles"},
                    "a map of parameters (impact_strength, area, mission_duration, wall_thickness, particles) or nothing");
    }
    s.impact_strength = optional_quantity(m, key, "impact_strength", dimension::torque, "J", s.impact_strength);
    s.area = optional_quantity(m, key, "area", dimension::area, area_unit, s.area);
    s.mission_duration = optional_quantity(m, key, "mission_duration", dimension::time, time_unit, s.mission_duration);
    s.wall_thickness = optional_quantity(m, key, "wall_thickness", dimension::length, "mm", s.wall_thickness);
    const auto particles = entry(m, "particles");
    if (!particles) {
      note_default(key + ".particles", "none");
      return s;
    }
    const std::string expected = "a list of particles, each {name, mass, speed} or {name, diameter, density, speed}";
    for (const yaml_value& item : particles->as_list(expected)) {
      const yaml_map p = item.as_map({"name", "mass", "diameter", "density", "speed"}, "a particle: {name, mass | diameter and density, speed}");
      impact_particle_settings x;
      x.name = p.require("name", "a particle name, e.g. 'meteoroid 1e-5 g'").as_nonempty_text("a particle name");
      const auto mass = p.find("mass");
      const auto diameter = p.find("diameter");
      const auto density = p.find("density");
      if (mass && (diameter || density)) {
        mass->fail("value '" + mass->written() + "' is given together with " + (diameter ? "diameter" : "density"),
                   "either mass, or diameter and density");
      }
      if (mass) {
        x.mass = mass->as_quantity(dimension::mass, "g");
      } else {
        x.diameter = p.require("diameter", "a diameter (with density) or a mass, e.g. diameter: 0.01 cm")
                         .as_quantity(dimension::length, "cm");
        x.density = read_density(p.require("density", "a density with the diameter, e.g. 2.7 g/cm^3"));
      }
      if (auto speed = p.find("speed")) {
        x.speed = speed->as_quantity(dimension::velocity, velocity_unit);
      } else {
        note_default(item.key() + ".speed", "10 km/s");
      }
      s.particles.push_back(std::move(x));
    }
    return s;
  }

  propagate_analysis_settings read_propagate(const std::optional<yaml_value>& v, const std::string& key) {
    propagate_analysis_settings s;
    std::optional<yaml_map> m;
    if (v && !v->is_null()) m = v->as_map({"frames", "geodetic", "elements"}, "a map of parameters (frames, geodetic, elements) or nothing");
    if (auto frames = entry(m, "frames")) {
      const std::vector<std::string_view> names = frame_id_names.names();
      s.frames.clear();
      for (const yaml_value& f : frames->as_list("a list of frames, e.g. [gcrf, itrf]")) s.frames.push_back(read_frame(f, names));
    } else {
      std::vector<std::string> names;
      for (frame_id f : s.frames) names.emplace_back(to_string(f));
      note_default(key + ".frames", list_text(names));
    }
    if (auto g = entry(m, "geodetic")) {
      s.geodetic = g->as_bool();
    } else {
      note_default(key + ".geodetic", s.geodetic ? "true" : "false");
    }
    if (auto e = entry(m, "elements")) {
      s.elements = e->as_bool();
    } else {
      note_default(key + ".elements", s.elements ? "true" : "false");
    }
    return s;
  }

  // --- orbit design analyses (cases/README.md, "Orbit design") --------------------------------
  /// The parameters map of a design analysis (required: these analyses have no sensible default).
  yaml_map design_map(const std::optional<yaml_value>& v, const std::string& key,
                      const std::vector<std::string_view>& keys, const std::string& expected) const {
    if (!v || v->is_null()) {
      const yaml_value& at = v ? *v : *m_analysis_item;
      at.fail("value '" + at.written() + "' has no parameters for " + key.substr(key.rfind('.') + 1), expected);
    }
    return v->as_map(keys, expected);
  }

  design_sso_settings read_design_sso(const std::optional<yaml_value>& v, const std::string& key) {
    design_sso_settings s;
    const std::string expected = "a map with altitude or inclination (and eccentricity, ltan, beta_days), e.g. "
                                 "{altitude: 800 km, ltan: '10:30'}";
    const yaml_map m = design_map(v, key, {"altitude", "inclination", "eccentricity", "ltan", "beta_days"}, expected);
    const auto altitude = m.find("altitude");
    const auto inclination = m.find("inclination");
    if (altitude && inclination) {
      inclination->fail("value '" + inclination->written() + "' is given with altitude " + altitude->written(),
                        "exactly one of altitude (-> inclination) and inclination (-> altitude)");
    }
    if (!altitude && !inclination) m.require("altitude", "an altitude (or an inclination), e.g. 800 km");
    if (altitude) s.altitude = altitude->as_quantity(dimension::length, length_unit);
    if (inclination) s.inclination = inclination->as_quantity(dimension::angle, angle_unit);
    s.eccentricity = optional_quantity(m, key, "eccentricity", dimension::dimensionless, "", 0.0);
    if (auto l = m.find("ltan")) {
      const std::string text = l->as_text("a local time, e.g. '10:30'");
      try {
        s.ltan_hours = parse_local_time_hours(text);
      } catch (const invalid_input&) {
        l->fail("value '" + text + "' is not a local time", std::string(rules::local_time.expected));
      }
    }
    s.beta_days = optional_quantity(m, key, "beta_days", dimension::dimensionless, "", s.beta_days, "days");
    return s;
  }

  design_rgt_settings read_design_rgt(const std::optional<yaml_value>& v, const std::string& key) {
    design_rgt_settings s;
    const std::string expected = "a map with revolutions and days, or min_altitude, max_altitude and max_days (and "
                                 "sun_synchronous, inclination, eccentricity), e.g. {revolutions: 15, days: 1}";
    const yaml_map m = design_map(v, key, {"revolutions", "days", "min_altitude", "max_altitude", "max_days",
                                           "sun_synchronous", "inclination", "eccentricity"}, expected);
    const auto revolutions = m.find("revolutions");
    const auto days = m.find("days");
    if (revolutions.has_value() != days.has_value()) {
      const yaml_value& given = revolutions ? *revolutions : *days;
      given.fail("value '" + given.written() + "' is given without " + (revolutions ? "days" : "revolutions"),
                 "both revolutions and days (one solution) or neither (a search over an altitude range)");
    }
    if (revolutions) {
      s.revolutions = read_integer(*revolutions, "an integer in [1, 10000]");
      s.days = read_integer(*days, "an integer in [1, 100]");
      for (std::string_view name : {"min_altitude", "max_altitude", "max_days"}) {
        if (auto given = m.find(name)) {
          given->fail("value '" + given->written() + "' is given with revolutions and days",
                      "no " + std::string(name) + " when revolutions and days are given");
        }
      }
    } else {
      s.min_altitude = optional_quantity(m, key, "min_altitude", dimension::length, length_unit, s.min_altitude);
      s.max_altitude = optional_quantity(m, key, "max_altitude", dimension::length, length_unit, s.max_altitude);
      if (auto d = m.find("max_days")) {
        s.max_days = read_integer(*d, "an integer in [1, 100]");
      } else {
        note_default(key + ".max_days", std::to_string(s.max_days));
      }
    }
    s.sun_synchronous = optional_bool(m, key, "sun_synchronous", m.find("inclination") ? false : true);
    if (auto i = m.find("inclination")) {
      if (s.sun_synchronous) {
        i->fail("value '" + i->written() + "' is given with sun_synchronous: true",
                "no inclination (it is solved) or sun_synchronous: false");
      }
      s.inclination = i->as_quantity(dimension::angle, angle_unit);
    } else if (!s.sun_synchronous) {
      m.require("inclination", "an inclination when sun_synchronous is false, e.g. 51.6 deg");
    }
    s.eccentricity = optional_quantity(m, key, "eccentricity", dimension::dimensionless, "", 0.0);
    return s;
  }

  design_frozen_settings read_design_frozen(const std::optional<yaml_value>& v, const std::string& key) {
    design_frozen_settings s;
    const yaml_map m = design_map(v, key, {"altitude", "inclination"},
                                  "a map with altitude (and inclination; default sun-synchronous), e.g. {altitude: 800 km}");
    s.altitude = required_quantity(m, "altitude", dimension::length, length_unit);
    if (auto i = m.find("inclination")) {
      s.inclination = i->as_quantity(dimension::angle, angle_unit);
    } else {
      note_default(key + ".inclination", "sun-synchronous");
    }
    return s;
  }

  design_walker_settings read_design_walker(const std::optional<yaml_value>& v, const std::string& key) {
    design_walker_settings s;
    const yaml_map m = design_map(v, key, {"pattern", "inclination", "altitude", "type", "raan0"},
                                  "a map with pattern and altitude (and type: delta | star, raan0), e.g. "
                                  "{pattern: '56:24/3/1', altitude: 23222 km}");
    const yaml_value pattern = m.require("pattern", "a Walker pattern 'i:t/p/f', e.g. '56:24/3/1'");
    s.pattern = pattern.as_nonempty_text("a Walker pattern 'i:t/p/f', e.g. '56:24/3/1'");
    if (auto i = m.find("inclination")) s.inclination = i->as_quantity(dimension::angle, angle_unit);
    s.altitude = required_quantity(m, "altitude", dimension::length, length_unit);
    if (auto t = m.find("type")) {
      s.star = read_choice(*t, walker_type_names);
    } else {
      note_default(key + ".type", "delta");
    }
    s.raan0 = optional_quantity(m, key, "raan0", dimension::angle, angle_unit, 0.0);
    return s;
  }

  /// A direction [x, y, z] (non-zero) or the word `worst` (zero: the analysis searches).
  static vec3 read_direction(const yaml_value& v) {
    const std::string expected = "worst, or a direction in body axes, a list of 3 numbers, e.g. [1, 0, 0]";
    if (v.node().IsScalar()) {
      const std::string text = v.as_text(expected);
      if (text == "worst") return vec3::Zero();
      v.fail("value '" + text + "' is not a direction", expected);
    }
    const vec3 d = v.as_vec3(dimension::dimensionless, "");
    if (!(d.norm() > 0.0)) v.fail("value '" + v.written() + "' is a zero vector", expected);
    return d;
  }

  disturbance_torques_settings read_disturbance_torques(const std::optional<yaml_value>& v, const std::string& key) {
    disturbance_torques_settings s;
    std::optional<yaml_map> m;
    if (v && !v->is_null()) {
      m = v->as_map({"mode", "attitude", "sun_axis", "density", "solar_pressure", "velocity_direction",
                     "sun_direction", "drag_area", "srp_area", "gravity_gradient_angle", "torque_arm", "eclipse", "orbits",
                     "step", "compare", "compare_source", "assumptions"},
                    "a map of parameters (mode, attitude, atmosphere, ...; cases/README.md) or nothing");
    }
    if (auto mode = entry(m, "mode")) {
      s.mode = read_choice(*mode, torque_analysis_mode_names);
    } else {
      note_default(key + ".mode", std::string(to_string(s.mode)));
    }
    const bool history = s.mode == torque_analysis_mode::time_history;
    // Each mode's own parameters, and only those.
    for (std::string_view name : {"density", "velocity_direction", "sun_direction", "drag_area", "srp_area",
                                  "gravity_gradient_angle", "torque_arm", "compare", "compare_source"}) {
      if (auto given = entry(m, name); given && history) {
        given->fail("value '" + given->written() + "' is a parameter of mode worst_case, but mode is time_history",
                    "mode: worst_case (or no " + std::string(name) + ")");
      }
    }
    for (std::string_view name : {"attitude", "sun_axis", "eclipse"}) {
      if (auto given = entry(m, name); given && !history) {
        given->fail("value '" + given->written() + "' is a parameter of mode time_history, but mode is worst_case",
                    "mode: time_history (or no " + std::string(name) + ")");
      }
    }
    if (history) {
      if (auto a = entry(m, "attitude")) {
        s.attitude.profile = read_choice(*a, attitude_profile_names);
      } else {
        note_default(key + ".attitude", "nadir");
      }
      if (auto axis = entry(m, "sun_axis")) {
        if (s.attitude.profile != attitude_profile::sun_pointing) {
          axis->fail("value '" + axis->written() + "' is given for attitude " + std::string(to_string(s.attitude.profile)),
                     "sun_axis only with attitude: sun_pointing");
        }
        s.attitude.sun_axis = read_direction(*axis);
        if (s.attitude.sun_axis.isZero()) axis->fail("value 'worst' is not an axis", "a body axis, e.g. [0, -1, 0]");
        if (s.attitude.sun_axis.normalized().cross(s.attitude.secondary_axis).norm() < 1e-6) {
          s.attitude.secondary_axis = vec3::UnitY();
        }
      } else if (s.attitude.profile == attitude_profile::sun_pointing) {
        note_default(key + ".sun_axis", "[0, 0, 1]");
      }
      s.eclipse = optional_bool(m, key, "eclipse", s.eclipse);
    }
    if (auto list = entry(m, "assumptions")) {
      for (const yaml_value& item : list->as_list("a list of texts, e.g. ['residual dipole assumed: not given']")) {
        s.assumptions.push_back(item.as_nonempty_text("a text"));
      }
    }
    // Default: the force model's (forces.srp.solar_pressure, itself constants::solar_pressure_1au by default).
    s.solar_pressure = optional_quantity(m, key, "solar_pressure", dimension::pressure, "N/m^2",
                                         m_out.forces.srp.solar_pressure);
    s.orbits = optional_quantity(m, key, "orbits", dimension::dimensionless, "", s.orbits);
    s.step = optional_quantity(m, key, "step", dimension::time, time_unit, s.step);
    if (history) return s;
    if (auto d = entry(m, "density")) s.density = read_density(*d);
    else note_default(key + ".density", "0 (the highest density of the atmosphere on the orbit)");
    if (auto d = entry(m, "velocity_direction")) s.velocity_direction = read_direction(*d);
    else note_default(key + ".velocity_direction", "worst");
    if (auto d = entry(m, "sun_direction")) s.sun_direction = read_direction(*d);
    else note_default(key + ".sun_direction", "worst");
    s.drag_area = optional_quantity(m, key, "drag_area", dimension::area, area_unit, s.drag_area);
    s.srp_area = optional_quantity(m, key, "srp_area", dimension::area, area_unit, s.srp_area);
    s.gravity_gradient_angle = optional_quantity(m, key, "gravity_gradient_angle", dimension::angle, angle_unit, s.gravity_gradient_angle);
    if (auto arm = entry(m, "torque_arm")) {
      s.torque_arm = read_choice(*arm, torque_arm_convention_names);
    } else {
      note_default(key + ".torque_arm", std::string(to_string(s.torque_arm)));
    }
    if (auto c = entry(m, "compare")) {
      const yaml_map cm = c->as_map(disturbance_torque_names.names(),
                                    "a map of published torques by name (aerodynamic, solar_radiation, gravity_gradient, "
                                    "magnetic), e.g. {aerodynamic: 1.378e-5 N m}");
      for (std::size_t i = 0; i < cm.entries().size(); ++i) {
        s.compare.emplace_back(disturbance_torque_names.parse(cm.name(i)),
                               cm.entries()[i].as_quantity(dimension::torque, "N m"));
      }
    }
    if (auto c = entry(m, "compare_source")) s.compare_source = c->as_nonempty_text("a text naming the published source");
    return s;
  }

  actuator_sizing_settings read_actuator_sizing(const std::optional<yaml_value>& v, const std::string& key) {
    actuator_sizing_settings s;
    std::optional<yaml_map> m;
    if (v && !v->is_null()) {
      m = v->as_map({"wheel_torques", "magnetorquer_torques", "wheel_axis", "wheel_momentum", "wheel_max_torque",
                     "wheel_mass", "torque_margin", "momentum_margin", "dipole_margin", "unloading_time",
                     "unloading_orbits", "field_min", "magnetorquer_dipole", "magnetorquer_saturation_dipole",
                     "magnetorquer_mass", "magnetorquers", "initial_rate", "final_rate"},
                    "a map of parameters (wheel_momentum, unloading_orbits, ...; cases/README.md) or nothing");
    }
    for (auto [name, target] : {std::pair{"wheel_torques", &s.wheel_torques},
                                std::pair{"magnetorquer_torques", &s.magnetorquer_torques}}) {
      if (auto list = entry(m, name)) {
        target->clear();
        const std::vector<yaml_value> items = list->as_list("a list of torque names, e.g. [aerodynamic]");
        for (std::size_t i = 0; i < items.size(); ++i) {
          const disturbance_torque n = read_choice(items[i], disturbance_torque_names);
          for (std::size_t j = 0; j < target->size(); ++j) {
            if ((*target)[j] == n) {
              items[i].fail("value '" + std::string(to_string(n)) + "' repeats " + std::string(name) + "[" +
                                std::to_string(j) + "]",
                            "each torque at most once");
            }
          }
          target->push_back(n);
        }
      } else {
        note_default(key + "." + name, list_text(*target));
      }
    }
    if (auto axis = entry(m, "wheel_axis")) {
      s.wheel_axis = read_choice(*axis, body_axis_names);
    } else {
      note_default(key + ".wheel_axis", "y");
    }
    s.wheel_momentum = optional_quantity(m, key, "wheel_momentum", dimension::momentum, "N m s", s.wheel_momentum);
    s.wheel_max_torque = optional_quantity(m, key, "wheel_max_torque", dimension::torque, "N m", 0.0);
    s.wheel_mass = optional_quantity(m, key, "wheel_mass", dimension::mass, mass_unit, 0.0);
    s.torque_margin = optional_quantity(m, key, "torque_margin", dimension::dimensionless, "", 0.0);
    s.momentum_margin = optional_quantity(m, key, "momentum_margin", dimension::dimensionless, "", 0.0);
    s.dipole_margin = optional_quantity(m, key, "dipole_margin", dimension::dimensionless, "", 0.0);
    const auto time = entry(m, "unloading_time");
    const auto orbits = entry(m, "unloading_orbits");
    if (time && orbits) {
      orbits->fail("value '" + orbits->written() + "' is given together with unloading_time (at " + time->position() + ")",
                   "either unloading_time or unloading_orbits");
    }
    if (time) {
      s.unloading_time = time->as_quantity(dimension::time, time_unit);
    } else {
      s.unloading_orbits = optional_quantity(m, key, "unloading_orbits", dimension::dimensionless, "",
                                             s.unloading_orbits);
    }
    s.field_min = optional_quantity(m, key, "field_min", dimension::magnetic_field, "T", 0.0);
    s.magnetorquer_dipole = optional_quantity(m, key, "magnetorquer_dipole", dimension::dipole, "A m^2", 0.0);
    s.magnetorquer_saturation_dipole = optional_quantity(m, key, "magnetorquer_saturation_dipole", dimension::dipole, "A m^2", 0.0);
    s.magnetorquer_mass = optional_quantity(m, key, "magnetorquer_mass", dimension::mass, mass_unit, 0.0);
    if (auto n = entry(m, "magnetorquers")) s.magnetorquers = read_integer(*n, "an integer in [0, 100], e.g. 3");
    else note_default(key + ".magnetorquers", std::to_string(s.magnetorquers));
    s.initial_rate = optional_quantity(m, key, "initial_rate", dimension::angular_rate, "deg/s", s.initial_rate);
    s.final_rate = optional_quantity(m, key, "final_rate", dimension::angular_rate, "deg/s", s.final_rate);
    return s;
  }

  void read_output(const std::optional<yaml_value>& v) {
    output_settings& out = m_out.output;
    std::optional<yaml_map> m;
    if (v && !v->is_null()) m = v->as_map({"formats"}, "a map with formats, e.g. {formats: [text, json, csv]}");
    if (auto formats = entry(m, "formats")) {
      out.formats.clear();
      for (const yaml_value& f : formats->as_list("a list of report formats, e.g. [text, json, csv]")) {
        out.formats.push_back(read_choice(f, report_format_names));
      }
    } else {
      note_default("output.formats", list_text(out.formats));
    }
  }

  case_settings& m_out;
  bool m_notes = true;            ///< whether note_default records (off for unused sections)
  bool m_torques = false;         ///< the case lists a torque analysis (disturbance_torques, actuator_sizing)
  bool m_space_weather_analysis = false;  ///< the case lists an analysis reading space weather (atomic_oxygen, debris)
  std::string m_propagator_at;    ///< where propagation.propagator is written ("" when defaulted)
  const yaml_value* m_analysis_item = nullptr;  ///< the analyses[] item being read (for messages)
};

}  // namespace

case_settings load_case_text(const std::string& yaml_text, const std::string& display_name) {
  case_settings settings;
  settings.file = display_name;
  const yaml_value root = io_detail::parse_document(yaml_text, display_name, &settings.locations);
  try {
    case_reader(settings).read(root);
  } catch (const YAML::Exception& e) {
    // Not expected (every node is checked before it is converted); reported with its position.
    throw invalid_input(display_name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        ": YAML error: " + e.msg);
  }
  return settings;
}

case_settings load_case_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const bool exists = std::filesystem::exists(path, ec);
    throw invalid_input(path + ": " + (exists ? "is not a regular file" : "case file not found") +
                        ": expected the path of a YAML case file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw invalid_input(path + ": cannot open the case file (" + std::strerror(errno) + "): expected a readable file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return load_case_text(text.str(), path);
}

}  // namespace satforge
