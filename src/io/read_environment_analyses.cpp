/// @file read_environment_analyses.cpp  The readers of the environment analyses: atomic_oxygen,
/// meteoroids, debris, impacts (case_reader.hpp).
#include <sstream>

#include "case_reader.hpp"

#include "did_you_mean.hpp"
#include "satforge/environment/erosion_materials.hpp"

namespace satforge::io_detail {

atomic_oxygen_analysis_settings case_reader::read_atomic_oxygen(const std::optional<yaml_value>& v, const std::string& key) {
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

meteoroids_analysis_settings case_reader::read_meteoroids(const std::optional<yaml_value>& v, const std::string& key) {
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

debris_analysis_settings case_reader::read_debris(const std::optional<yaml_value>& v, const std::string& key) {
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

impacts_analysis_settings case_reader::read_impacts(const std::optional<yaml_value>& v, const std::string& key) {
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

}  // namespace satforge::io_detail
