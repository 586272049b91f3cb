/// @file read_forces.cpp  The case file's `forces:`: gravity, drag, srp, third_body, relativity,
/// ephemeris (case_reader.hpp).
#include "case_reader.hpp"

#include "../analyses/case_rules.hpp"
#include "satforge/core/constants.hpp"

namespace satforge::io_detail {

namespace rules = case_rules;

void case_reader::read_forces(const std::optional<yaml_value>& v) {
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

void case_reader::read_gravity(const std::optional<yaml_value>& v) {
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

void case_reader::read_drag(const std::optional<yaml_value>& v) {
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

void case_reader::read_srp(const std::optional<yaml_value>& v) {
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

void case_reader::read_ephemeris(const std::optional<yaml_value>& v) {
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

}  // namespace satforge::io_detail
