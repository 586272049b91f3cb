/// @file read_orbit.cpp  The case file's `orbit:` (keplerian, circular, cartesian, tle) and
/// `epoch:` (case_reader.hpp).
#include <filesystem>
#include <fstream>

#include "case_reader.hpp"

#include "../analyses/case_rules.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/meanelements/omm.hpp"

namespace satforge::io_detail {

namespace rules = case_rules;

void case_reader::read_orbit(const yaml_value& v) {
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

void case_reader::read_keplerian(const yaml_value& v) {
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

void case_reader::read_circular(const yaml_value& v) {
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

void case_reader::read_cartesian(const yaml_value& v) {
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

void case_reader::read_tle(const yaml_value& v) {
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

}  // namespace satforge::io_detail
