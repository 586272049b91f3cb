/// @file read_analyses.cpp  The case file's `analyses:` list, and the readers of propagate,
/// disturbance_torques and actuator_sizing (case_reader.hpp; the others:
/// read_environment_analyses.cpp, read_design.cpp).
#include "case_reader.hpp"

#include "satforge/analyses/analysis_registry.hpp"

namespace satforge::io_detail {

void case_reader::read_analyses(const yaml_value& v) {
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

propagate_analysis_settings case_reader::read_propagate(const std::optional<yaml_value>& v, const std::string& key) {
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

disturbance_torques_settings case_reader::read_disturbance_torques(const std::optional<yaml_value>& v, const std::string& key) {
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

actuator_sizing_settings case_reader::read_actuator_sizing(const std::optional<yaml_value>& v, const std::string& key) {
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

}  // namespace satforge::io_detail
