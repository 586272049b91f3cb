/// @file read_design.cpp  The readers of the orbit-design analyses: design_sso, design_rgt,
/// design_frozen, design_walker (case_reader.hpp).
#include "case_reader.hpp"

#include "../analyses/case_rules.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/io/local_time.hpp"

namespace satforge::io_detail {

namespace rules = case_rules;

yaml_map case_reader::design_map(const std::optional<yaml_value>& v, const std::string& key,
                                 const std::vector<std::string_view>& keys, const std::string& expected) const {
  if (!v || v->is_null()) {
    const yaml_value& at = v ? *v : *m_analysis_item;
    at.fail("value '" + at.written() + "' has no parameters for " + key.substr(key.rfind('.') + 1), expected);
  }
  return v->as_map(keys, expected);
}

design_sso_settings case_reader::read_design_sso(const std::optional<yaml_value>& v, const std::string& key) {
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

design_rgt_settings case_reader::read_design_rgt(const std::optional<yaml_value>& v, const std::string& key) {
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

design_frozen_settings case_reader::read_design_frozen(const std::optional<yaml_value>& v, const std::string& key) {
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

design_walker_settings case_reader::read_design_walker(const std::optional<yaml_value>& v, const std::string& key) {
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

}  // namespace satforge::io_detail
