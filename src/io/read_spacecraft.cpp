/// @file read_spacecraft.cpp  The case file's `spacecraft:`: mass and cannonball properties, body,
/// surface, panels, components and residual dipole (case_reader.hpp).
#include <cmath>

#include "case_reader.hpp"

namespace satforge::io_detail {

void case_reader::read_spacecraft(const std::optional<yaml_value>& v) {
  spacecraft_settings& sc = m_out.spacecraft;
  const spacecraft_settings defaults;
  std::optional<yaml_map> m;
  if (v && !v->is_null()) {
    m = v->as_map({"mass", "drag_area", "drag_coefficient", "srp_area", "reflectivity_coefficient", "body", "surface",
                   "panels", "components", "components_inside_body", "residual_dipole"},
                  "a map of spacecraft properties (mass, drag_area, drag_coefficient, srp_area, "
                  "reflectivity_coefficient; body, surface, panels, components, residual_dipole)");
    if (m_out.propagation.propagator != propagator_kind::numerical && !m_force_model) {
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

void case_reader::check_component_mass(const std::optional<yaml_map>& m, spacecraft_settings& sc) {
  double total = 0.0;
  for (const mass_component& c : m_out.spacecraft_model.components) total += c.mass;
  if (entry(m, "mass")) return;  // validate() checks it against the components' total
  // The mass default was noted by optional_quantity: replace it by the components' sum.
  if (!m_out.defaults_applied.empty() && m_out.defaults_applied.back().rfind("spacecraft.mass = ", 0) == 0) {
    m_out.defaults_applied.pop_back();
  }
  sc.mass = total;
  note_default("spacecraft.mass", number_text(total) + " kg (the sum of the components)");
}

surface_properties case_reader::read_surface(const yaml_map& m, surface_properties s, bool with_cd) {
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

void case_reader::read_spacecraft_model(const std::optional<yaml_map>& m, const std::optional<yaml_value>& v) {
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
  // validate() checks that the components fit the body box.
}

panel case_reader::panel_as_read(double area, const vec3& normal, const vec3& centre, const surface_properties& surface) {
  panel p = make_panel(0.0, normal, centre, surface_properties{});
  p.area = area;
  p.drag_coefficient = surface.drag_coefficient;
  p.absorptivity = surface.absorptivity;
  p.specular_reflectivity = surface.specular_reflectivity;
  p.diffuse_reflectivity = surface.diffuse_reflectivity;
  return p;
}

mass_component case_reader::read_component(const yaml_value& item) {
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

}  // namespace satforge::io_detail
