/// @file read_lifetime.cpp  The reader of the `lifetime` analysis (case_reader.hpp); its ranges are
/// validate()'s (lifetime_analysis.cpp).
#include "case_reader.hpp"

namespace satforge::io_detail {

lifetime_analysis_settings case_reader::read_lifetime(const std::optional<yaml_value>& v, const std::string& key) {
  lifetime_analysis_settings s;
  std::optional<yaml_map> m;
  if (v && !v->is_null()) {
    m = v->as_map({"method", "stop_altitude", "max_duration", "rule", "step", "quadrature_points", "monte_carlo"},
                  "a map of parameters (method, stop_altitude, max_duration, rule, step, quadrature_points, "
                  "monte_carlo) or nothing");
  }
  if (auto method = entry(m, "method")) {
    s.method = read_choice(*method, lifetime_method_names);
  } else {
    note_default(key + ".method", std::string(lifetime_method_names.to_string(s.method)));
  }
  if (auto h = entry(m, "stop_altitude")) {
    s.stop_altitude = h->as_quantity(dimension::length, "km");
  } else {
    note_default(key + ".stop_altitude", "120 km");
  }
  if (auto cap = entry(m, "max_duration")) {
    s.max_duration = cap->as_quantity(dimension::time, "yr");
  } else {
    note_default(key + ".max_duration", "100 years (averaged), propagation.duration (numerical)");
  }
  if (auto rule = entry(m, "rule")) {
    s.rule = rule->as_quantity(dimension::time, "yr");
  } else {
    note_default(key + ".rule", "25 years");
  }
  if (auto step = entry(m, "step")) {
    s.step = step->as_quantity(dimension::time, "d");
  } else {
    note_default(key + ".step", "10 days (averaged), 1 day (numerical and both)");
  }
  if (auto nodes = entry(m, "quadrature_points")) s.quadrature_points = read_integer(*nodes, "an integer, e.g. 32");
  if (auto mc = entry(m, "monte_carlo")) {
    const yaml_map c = mc->as_map({"samples", "seed", "drag_coefficient", "drag_area", "mass", "semi_major_axis",
                                   "eccentricity", "percentile"},
                                  "a map {samples, seed, drag_coefficient, drag_area, mass (relative 1-sigma, e.g. 0.1), "
                                  "semi_major_axis, eccentricity (1-sigma), percentile: [low, high]}");
    lifetime_monte_carlo_options& o = s.monte_carlo;
    o.samples = read_integer(c.require("samples", "the number of runs, e.g. 1000"), "an integer, e.g. 1000");
    if (auto seed = c.find("seed")) o.seed = static_cast<unsigned long long>(read_integer(*seed, "an integer >= 0, e.g. 1"));
    lifetime_dispersions& d = o.dispersions;
    for (const auto& [name, value] : {std::pair<std::string_view, double*>{"drag_coefficient", &d.drag_coefficient},
                                      {"drag_area", &d.drag_area},
                                      {"mass", &d.mass},
                                      {"eccentricity", &d.eccentricity}}) {
      if (auto given = c.find(name)) *value = given->as_quantity(dimension::dimensionless, "");
    }
    if (auto a = c.find("semi_major_axis")) d.semi_major_axis = a->as_quantity(dimension::length, "km");
    if (auto p = c.find("percentile")) {
      const std::vector<yaml_value> range = p->as_list("a list [low, high] of percentiles, e.g. [5, 95]");
      if (range.size() != 2) p->fail("value '" + p->written() + "' is not two percentiles", "[low, high], e.g. [5, 95]");
      d.percentile_low = range[0].as_quantity(dimension::dimensionless, "");
      d.percentile_high = range[1].as_quantity(dimension::dimensionless, "");
    }
  }
  return s;
}

}  // namespace satforge::io_detail
