/// @file case_loader.cpp  Case file (YAML) -> case_settings: load_case_file, load_case_text, the
/// case as a whole and the readers every section shares (case_reader.hpp); the schema is
/// cases/README.md.
#include "satforge/io/case_loader.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "case_reader.hpp"
#include "did_you_mean.hpp"
#include "satforge/analyses/analysis_registry.hpp"
#include "satforge/core/errors.hpp"

namespace satforge::io_detail {

void case_reader::read(const yaml_value& root) {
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
  // The averaged lifetime builds the force model itself: spacecraft and forces with any propagator.
  m_force_model = lists_analysis_where(top.find("analyses"), &analysis_info::uses_force_model);
  struct numerical_section {
    std::string_view name, what, or_else;
    bool used_otherwise;  ///< another use allows the section with any propagator
  };
  const std::string spacecraft_users = analyses_where(&analysis_info::uses_spacecraft_model) + " or " +
                                       analyses_where(&analysis_info::uses_force_model);
  const std::string forces_users = ", or an analysis that uses them: " + analyses_where(&analysis_info::uses_force_model);
  const std::string spacecraft_else = ", or an analysis that uses it: " + spacecraft_users;
  for (const numerical_section& s :
       {numerical_section{"spacecraft", "spacecraft properties are", spacecraft_else, m_torques || m_force_model},
        numerical_section{"forces", "forces are", forces_users, m_force_model}}) {
    if (auto given = top.find(s.name); given && !numerical && !s.used_otherwise) {
      given->fail(std::string(s.what) + " used only by propagator: numerical, but " + propagator_text(),
                  "propagation.propagator: numerical (or no " + std::string(s.name) + " section)" +
                      std::string(s.or_else));
    }
  }
  const bool force_model = numerical || m_force_model;
  m_notes = force_model || m_torques;
  read_spacecraft(top.find("spacecraft"));
  m_notes = force_model;
  read_forces(top.find("forces"));
  // The environment's defaults are recorded when something uses it (drag, the torque analyses).
  m_notes = (force_model && m_out.forces.drag.enabled) || m_torques;
  read_environment(top.find("environment"));
  m_notes = true;
  read_analyses(top.require("analyses", "a list of analyses, e.g. 'analyses: [propagate]'"));
  read_output(top.find("output"));
}

void case_reader::note_default(const std::string& key, const std::string& value) {
  if (m_notes) m_out.defaults_applied.push_back(key + " = " + value + " (default)");
}

std::string case_reader::propagator_text() const {
  return "propagation.propagator is " + std::string(to_string(m_out.propagation.propagator)) +
         (m_propagator_at.empty() ? " (the default)" : " (at " + m_propagator_at + ")");
}

void case_reader::require_numerical(const std::optional<yaml_value>& v) const {
  if (!v || m_out.propagation.propagator == propagator_kind::numerical) return;
  const std::string name = v->key().substr(v->key().rfind('.') + 1);
  v->fail("value '" + v->written() + "' is used only by propagator: numerical, but " + propagator_text(),
          "propagation.propagator: numerical (or no " + name + ")");
}

std::optional<bool> case_reader::switch_or_map(const yaml_value& v, std::string_view expected) {
  if (v.node().IsMap()) return std::nullopt;
  return v.as_bool(expected);
}

bool case_reader::optional_bool(const std::optional<yaml_map>& map, const std::string& key, std::string_view name, bool fallback) {
  if (auto v = entry(map, name)) return v->as_bool();
  note_default(key + "." + std::string(name), fallback ? "true" : "false");
  return fallback;
}

int case_reader::read_integer(const yaml_value& v, const std::string& expected) {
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
  return static_cast<int>(v.read_as(x));
}

double case_reader::read_density(const yaml_value& v) {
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
  return v.read_as(value);
}

std::optional<yaml_value> case_reader::entry(const std::optional<yaml_map>& map, std::string_view name) {
  return map ? map->find(name) : std::nullopt;
}

double case_reader::optional_quantity(const std::optional<yaml_map>& map, const std::string& section,
                                      std::string_view name, dimension dim, std::string_view unit, double fallback,
                                      std::string_view label) {
  if (auto v = entry(map, name)) return v->as_quantity(dim, unit);
  note_default(section + "." + std::string(name),
               label.empty() ? quantity_text(fallback, dim, unit) : number_text(fallback) + " " + std::string(label));
  return fallback;
}

double case_reader::required_quantity(const yaml_map& map, std::string_view name, dimension dim, std::string_view unit) {
  return map.require(name, std::string(describe(dim)) + ", e.g. " + std::string(example(dim))).as_quantity(dim, unit);
}

void case_reader::read_epoch(const yaml_value& v) {
  constexpr std::string_view expected = "an ISO 8601 date and time, e.g. 2005-01-01T00:00:00Z";
  const std::string text = v.as_text(expected);
  try {
    m_out.start = epoch::parse(text);
  } catch (const invalid_input& e) {
    v.fail("value '" + text + "' is not a valid epoch (" + e.what() + ")", expected);
  }
}

frame_id case_reader::read_frame(const yaml_value& v, const std::vector<std::string_view>& suggest) {
  const std::string expected = "one of " + io_detail::join_names(suggest);
  const std::string text = v.as_text("a frame name, " + expected);
  try {
    return parse_frame_id(text);
  } catch (const invalid_input&) {
    v.fail("value '" + text + "' is not a frame" + io_detail::did_you_mean(text, suggest), expected);
  }
}

std::string case_reader::read_name(const yaml_value& v, const std::vector<std::string_view>& names, std::string_view what) {
  const std::string expected = "one of " + io_detail::join_names(names);
  const std::string text = v.as_text(expected);
  for (std::string_view n : names) {
    if (n == text) return text;
  }
  v.fail("value '" + text + "' is not " + std::string(what) + io_detail::did_you_mean(text, names), expected);
}

bool case_reader::lists_analysis_where(const std::optional<yaml_value>& analyses, bool analysis_info::*flag) {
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

std::string case_reader::analyses_where(bool analysis_info::*flag) {
  std::vector<std::string_view> names;
  for (const analysis_info& a : analysis_table()) {
    if (a.*flag) names.push_back(a.name);
  }
  return io_detail::join_names(names);
}

std::string case_reader::case_relative(const std::string& written) const {
  const std::filesystem::path path(written);
  if (!path.is_relative()) return written;
  return (std::filesystem::path(m_out.file).parent_path() / path).lexically_normal().string();
}

std::string case_reader::data_file(const std::string& written) const {
  return is_shipped_file(written) ? written : case_relative(written);
}

std::vector<double> case_reader::read_quantities(const yaml_value& v, dimension dim, std::string_view unit,
                                                 std::string_view expected) {
  std::vector<double> out;
  for (const yaml_value& item : v.as_list(expected)) out.push_back(item.as_quantity(dim, unit));
  if (out.empty()) v.fail("value '" + v.written() + "' is empty", expected);
  return out;
}

vec3 case_reader::read_direction(const yaml_value& v) {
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

}  // namespace satforge::io_detail

namespace satforge {

case_settings load_case_text(const std::string& yaml_text, const std::string& display_name) {
  case_settings settings;
  settings.file = display_name;
  const io_detail::yaml_value root = io_detail::parse_document(yaml_text, display_name, &settings.locations);
  try {
    io_detail::case_reader(settings).read(root);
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
