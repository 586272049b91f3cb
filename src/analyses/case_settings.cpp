/// @file case_settings.cpp  case_settings::validate(): every value and cross-field rule of a case
/// (the rules themselves are in case_rules.hpp, shared with the case loader).
#include "satforge/analyses/case_settings.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <variant>

#include "case_rules.hpp"
#include "settings_checks.hpp"
#include "satforge/analyses/analysis_registry.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/gravity/gravity_coefficients.hpp"

namespace satforge {
namespace {

namespace rules = case_rules;

using settings_checks::check;
using settings_checks::check_integer;
using settings_checks::fail;
using settings_checks::fail_given;
using settings_checks::report_site;
using settings_checks::quoted;
using settings_checks::require_positive;

std::string form_name(orbit_settings::form kind) { return std::string(orbit_form_names.to_string(kind)); }

void validate_keplerian(const orbit_settings& o, const std::string& key, const report_site& site) {
  const input_location& at = o.where;
  check(site, key + ".semi_major_axis", o.semi_major_axis, rules::any_length);
  check(site, key + ".eccentricity", o.eccentricity, rules::eccentricity);
  check(site, key + ".inclination", o.inclination, rules::inclination);
  check(site, key + ".raan", o.raan, rules::any_angle);
  check(site, key + ".argument_of_periapsis", o.argument_of_periapsis, rules::any_angle);
  const std::string anomaly_key = key + (o.anomaly_is_mean ? ".mean_anomaly" : ".true_anomaly");
  check(site, anomaly_key, o.anomaly, rules::any_angle);

  const std::string e_text = rules::shown(o.eccentricity, rules::eccentricity);
  const std::string a_text = rules::shown(o.semi_major_axis, rules::any_length);
  if (o.eccentricity == 1.0) {
    fail(at, key + ".eccentricity", e_text, "describes a parabolic orbit, which Keplerian elements cannot",
         "e < 1 (ellipse) or e > 1 (hyperbola); use cartesian for a parabolic orbit");
  }
  if (o.eccentricity < 1.0 && !(o.semi_major_axis > 0.0)) {
    fail(at, key + ".semi_major_axis", a_text, "does not fit eccentricity " + e_text,
         "a semi-major axis > 0 for an elliptical orbit (e < 1)");
  }
  if (o.eccentricity > 1.0) {
    if (!(o.semi_major_axis < 0.0)) {
      fail(at, key + ".semi_major_axis", a_text, "does not fit eccentricity " + e_text,
           "a semi-major axis < 0 for a hyperbolic orbit (e > 1)");
    }
    const double limit = rules::hyperbolic_true_anomaly_limit(o.eccentricity);
    if (!o.anomaly_is_mean && !(std::abs(o.anomaly) < limit)) {
      fail(at, anomaly_key, rules::shown(o.anomaly, rules::any_angle),
           "is beyond the asymptotes of the hyperbola (e = " + e_text + ")",
           "|true_anomaly| < acos(-1/e) = " + rules::shown(limit, rules::any_angle));
    }
  }
}

void validate_orbit(const orbit_settings& o, const input_locations& locations) {
  const std::string key = std::string("orbit.") + form_name(o.kind);
  const input_location& at = o.where;
  const report_site site{locations, o.where};
  switch (o.kind) {
    case orbit_settings::form::keplerian:
      validate_keplerian(o, key, site);
      break;
    case orbit_settings::form::circular:
      check(site, key + ".altitude", o.altitude, rules::altitude);
      check(site, key + ".inclination", o.inclination, rules::inclination);
      check(site, key + ".raan", o.raan, rules::any_angle);
      check(site, key + ".argument_of_latitude", o.argument_of_latitude, rules::any_angle);
      break;
    case orbit_settings::form::cartesian: {
      check(site, key + ".position", o.position, rules::any_length);
      check(site, key + ".velocity", o.velocity, rules::any_velocity);
      if (o.position.norm() == 0.0) {
        fail(at, key + ".position", "[0, 0, 0]", "is the centre of the Earth", "a non-zero position");
      }
      bool supported = false;
      for (frame_id f : rules::initial_state_frames) supported = supported || f == o.frame;
      if (!supported) {
        fail(site, key + ".frame", std::string(to_string(o.frame)), "is not supported for an initial state yet",
             rules::one_of(rules::frame_names(rules::initial_state_frames)));
      }
      break;
    }
    case orbit_settings::form::tle:
      try {
        format_tle(o.tle_set);  // every field within the format's ranges
      } catch (const invalid_input& e) {
        throw invalid_input(at.describe() + ": " + key + ": " + e.what());
      }
      break;
  }
  check(site, "orbit.gm", o.gm, rules::gm);
}

/// "'x'" (a name as in messages).

void validate_propagation(const propagation_settings& p, const input_locations& locations) {
  const input_location& at = p.where;
  const report_site site{locations, p.where};
  check(site, "propagation.position_tolerance", p.position_tolerance, rules::position_tolerance);
  if (p.eop.source == eop_source::file && p.eop.file.empty()) {
    fail(at, "propagation.eop", "''", "is empty", "default, none or the path of an EOP file");
  }
  if (p.propagator != propagator_kind::numerical) {
    // The numerical propagator's options: only their defaults go with another propagator.
    const propagation_settings defaults;
    const std::string but =
        "is used only by propagator: numerical, but propagation.propagator is " + std::string(to_string(p.propagator));
    const std::string expected = "propagation.propagator: numerical (or the default ";
    if (p.equations != defaults.equations) {
      fail(at, "propagation.equations", quoted(to_string(p.equations)), but,
           expected + std::string(to_string(defaults.equations)) + ")");
    }
    if (p.position_tolerance != defaults.position_tolerance) {
      fail(at, "propagation.position_tolerance", rules::shown(p.position_tolerance, rules::position_tolerance), but,
           expected + rules::shown(defaults.position_tolerance, rules::position_tolerance) + ")");
    }
  }
  check(site, "propagation.duration", p.duration, rules::duration);
  check(site, "propagation.step", p.step, rules::step);
  if (p.step > p.duration) {
    fail(at, "propagation.step", rules::shown(p.step, rules::step),
         "is longer than propagation.duration (" + rules::shown(p.duration, rules::duration) + ")",
         "a step <= duration");
  }
  if (p.duration / p.step > rules::max_output_steps) {
    fail(at, "propagation.step", rules::shown(p.step, rules::step),
         "gives " + rules::number_text(std::floor(p.duration / p.step)) + " output steps over " +
             rules::shown(p.duration, rules::duration),
         "duration / step <= " + rules::number_text(rules::max_output_steps) + " (a longer step or a shorter duration)");
  }
}

/// propagation.events: the numerical propagator's only; each checked by validate_event.
void validate_events(const propagation_settings& p, const epoch& start) {
  if (p.events.empty()) return;
  if (p.propagator != propagator_kind::numerical) {
    std::string kinds;
    for (const event_settings& e : p.events) kinds += (kinds.empty() ? "" : ", ") + std::string(to_string(e.kind()));
    fail(p.events.front().where.line > 0 ? p.events.front().where : p.where, "propagation.events", "[" + kinds + "]",
         "is used only by propagator: numerical, but propagation.propagator is " + std::string(to_string(p.propagator)),
         "propagation.propagator: numerical (or no events)");
  }
  for (std::size_t i = 0; i < p.events.size(); ++i) {
    validate_event(p.events[i], "propagation.events[" + std::to_string(i) + "]", start, p.duration);
  }
}

void validate_spacecraft(const spacecraft_settings& sc, const report_site& at) {
  check(at, "spacecraft.mass", sc.mass, rules::mass);
  check(at, "spacecraft.drag_area", sc.drag_area, rules::area);
  check(at, "spacecraft.drag_coefficient", sc.drag_coefficient, rules::drag_coefficient);
  check(at, "spacecraft.srp_area", sc.srp_area, rules::area);
  check(at, "spacecraft.reflectivity_coefficient", sc.reflectivity_coefficient, rules::reflectivity_coefficient);
}

/// forces.gravity.file: a readable ICGEM file whose max_degree covers the degree asked for.
void validate_gravity_file(const gravity_settings& g, const input_location& at) {
  const std::string expected = "the path of a readable ICGEM .gfc file (relative to the case file's folder)";
  if (g.file.empty()) fail(at, "forces.gravity.file", "''", "is empty", expected);
  icgem_header header;
  try {
    header = read_icgem_header(g.file);
  } catch (const invalid_input& e) {
    fail(at, "forces.gravity.file", quoted(g.file), std::string("cannot be read (") + e.what() + ")", expected);
  }
  if (g.degree < 2 || g.degree > std::min(header.max_degree, 2700)) {
    fail(at, "forces.gravity.degree", std::to_string(g.degree), "is out of range for file " + g.file,
         "an integer in [2, " + std::to_string(std::min(header.max_degree, 2700)) + "] (the file's max_degree " +
             std::to_string(header.max_degree) + ")");
  }
}

void validate_gravity(const gravity_settings& g, const input_location& case_file, const input_locations& locations) {
  const input_location& at = g.where.line > 0 ? g.where : case_file;
  const report_site site{locations, at};
  const rules::gravity_model_rule& rule = rules::find_gravity_model(g.model);
  const std::string model(to_string(g.model));
  if (g.model != gravity_model_kind::file && !g.file.empty()) {
    fail(at, "forces.gravity.file", quoted(g.file), "is given with model " + model,
         "either model (a shipped field) or file (model 'file')");
  }
  if (!rule.has_degree) {
    // GM only: degree and order are not used (a case file that gives them is wrong).
    for (const std::string key : {"forces.gravity.degree", "forces.gravity.order"}) {
      if (site.given(key)) fail_given(site, key, "is given for model " + model, "no degree or order for " + model + " (GM only)");
    }
    return;
  }
  check_integer(site, "forces.gravity.degree", g.degree, rule.min_degree, rule.max_degree, rules::degree_expected(rule));
  if (g.model == gravity_model_kind::file) validate_gravity_file(g, at);
  const std::string expected = rules::order_expected(rule, g.degree);
  if (g.order < 0 || (rule.zonal_only && g.order != 0)) {
    fail(site, "forces.gravity.order", double(g.order), std::to_string(g.order), "is out of range", expected);
  }
  if (g.order > g.degree) {
    fail(site, "forces.gravity.order", double(g.order), std::to_string(g.order),
         "is greater than the degree (" + std::to_string(g.degree) + ")", expected);
  }
}

void validate_forces(const force_settings& f, const input_location& at, const input_locations& locations) {
  const report_site site{locations, at};
  validate_gravity(f.gravity, at, locations);
  if (site.given("forces.srp.solar_irradiance")) {
    // Given as the irradiance S (the pressure is S / c): checked as written.
    check(site, "forces.srp.solar_irradiance", f.srp.solar_pressure * constants::speed_of_light, rules::solar_irradiance);
  }
  check(site, "forces.srp.solar_pressure", f.srp.solar_pressure, rules::solar_pressure);
  check(site, "forces.srp.earth_radius", f.srp.earth_radius, rules::shadow_earth_radius);
  if (f.ephemeris.source == ephemeris_source::file && f.ephemeris.file.empty()) {
    const input_location& where = f.ephemeris.where.file.empty() ? at : f.ephemeris.where;
    fail(where, "forces.ephemeris.file", "''", "is empty", "the path of a JPL SPK file");
  }
  for (std::size_t i = 0; i < f.third_bodies.size(); ++i) {
    const std::string key = "forces.third_body[" + std::to_string(i) + "]";
    for (std::size_t j = 0; j < i; ++j) {
      if (f.third_bodies[i] == f.third_bodies[j]) {
        fail(at, key, quoted(to_string(f.third_bodies[i])), "repeats third_body[" + std::to_string(j) + "]",
             "each body at most once");
      }
    }
  }
}

/// Whether `f` is the default force model (what a case without `forces:` gets).
bool is_default(const force_settings& f) {
  const force_settings d;
  return f.gravity.model == d.gravity.model && f.gravity.degree == d.gravity.degree &&
         f.gravity.order == d.gravity.order && f.gravity.file == d.gravity.file && f.drag.enabled == d.drag.enabled &&
         f.srp.enabled == d.srp.enabled && f.srp.shadow == d.srp.shadow && f.srp.moon_shadow == d.srp.moon_shadow &&
         f.srp.solar_pressure == d.srp.solar_pressure && f.srp.earth_radius == d.srp.earth_radius &&
         f.third_bodies == d.third_bodies && f.relativity == d.relativity && f.ephemeris.source == d.ephemeris.source &&
         f.ephemeris.file == d.ephemeris.file;
}

bool is_default(const spacecraft_settings& sc) {
  const spacecraft_settings d;
  return sc.mass == d.mass && sc.drag_area == d.drag_area && sc.drag_coefficient == d.drag_coefficient &&
         sc.srp_area == d.srp_area && sc.reflectivity_coefficient == d.reflectivity_coefficient;
}

/// Rules between the propagator and the rest of the case.
void validate_propagator_fit(const case_settings& c) {
  const propagation_settings& p = c.propagation;
  bool force_model = false;  // an analysis builds the force model itself (the averaged lifetime)
  for (const analysis_settings& a : c.analyses) force_model = force_model || analysis_info_of(a.parameters).uses_force_model;
  if (p.propagator != propagator_kind::numerical && !force_model) {
    // Settings built in code cannot say whether a section was given: anything but the defaults
    // counts as given (the case loader checks the sections themselves, at their position).
    const std::string but =
        " used only by propagator: numerical, but propagation.propagator is " + std::string(to_string(p.propagator));
    if (!is_default(c.forces)) {
      throw invalid_input(p.where.describe() + ": forces: forces are" + but +
                          ": expected propagation.propagator: numerical (or the default forces)");
    }
    // The torque analyses use spacecraft.mass and drag_coefficient with any propagator; the
    // cannonball properties stay the numerical propagator's.
    bool torques = false;
    for (const analysis_settings& a : c.analyses) torques = torques || analysis_info_of(a.parameters).uses_spacecraft_model;
    const spacecraft_settings d;
    const bool cannonball_default = c.spacecraft.drag_area == d.drag_area && c.spacecraft.srp_area == d.srp_area &&
                                    c.spacecraft.reflectivity_coefficient == d.reflectivity_coefficient;
    if (torques ? !cannonball_default : !is_default(c.spacecraft)) {
      throw invalid_input(p.where.describe() + ": spacecraft: spacecraft properties are" + but +
                          ": expected propagation.propagator: numerical (or the default spacecraft" +
                          (torques ? " cannonball properties drag_area, srp_area, reflectivity_coefficient)" : ")"));
    }
  }
  if (p.propagator == propagator_kind::sgp4 && c.orbit.kind != orbit_settings::form::tle) {
    fail(report_site{c.locations, p.where}, "propagation.propagator", "'sgp4'",
         "needs mean elements, but the orbit is given as orbit." + form_name(c.orbit.kind),
         "orbit.tle (two lines, or file and catalog_number) for propagator: sgp4");
  }
  if (p.propagator == propagator_kind::j2_secular) {
    // The secular J2 drift is that of the mean elements of an ellipse: e < 1.
    const orbit_settings& o = c.orbit;
    const std::string key = std::string("orbit.") + form_name(o.kind);
    const std::string expected = "e < 1 for propagator: j2_secular (kepler or numerical for e >= 1)";
    if (o.kind == orbit_settings::form::keplerian && !(o.eccentricity < 1.0)) {
      fail(o.where, key + ".eccentricity", rules::shown(o.eccentricity, rules::eccentricity),
           "is not the eccentricity of an ellipse", expected);
    }
    if (o.kind == orbit_settings::form::cartesian) {
      // Eccentricity vector (Vallado, 4th ed., Algorithm 9, RV2COE): ((v^2 - mu/r) r - (r.v) v) / mu.
      const vec3& r = o.position;
      const vec3& v = o.velocity;
      const double e = (((v.squaredNorm() - o.gm / r.norm()) * r - r.dot(v) * v) / o.gm).norm();
      if (!(e < 1.0)) {
        fail(o.where, key, "with eccentricity " + rules::number_text(e), "is not an ellipse", expected);
      }
    }
  }
}

/// The optical fractions of `s` (and its C_D when `with_cd`) and their sum, at `key` (the surface
/// map or the panel).
void check_surface(const report_site& site, const std::string& key, const surface_properties& s, bool with_cd) {
  if (with_cd) check(site, key + ".drag_coefficient", s.drag_coefficient, rules::drag_coefficient);
  check(site, key + ".absorptivity", s.absorptivity, rules::fraction);
  check(site, key + ".specular_reflectivity", s.specular_reflectivity, rules::fraction);
  check(site, key + ".diffuse_reflectivity", s.diffuse_reflectivity, rules::fraction);
  const double sum = s.absorptivity + s.specular_reflectivity + s.diffuse_reflectivity;
  if (std::abs(sum - 1.0) > surface_properties::optical_sum_tolerance) {
    throw invalid_input(site.at(key).describe() + ": " + key + ": absorptivity " + rules::number_text(s.absorptivity) +
                        " + specular_reflectivity " + rules::number_text(s.specular_reflectivity) +
                        " + diffuse_reflectivity " + rules::number_text(s.diffuse_reflectivity) + " = " +
                        rules::number_text(sum) + ": expected optical fractions that sum to 1 (defaults: absorptivity 1, "
                        "the others 0)");
  }
}

/// "x, y, z" in cm.
std::string vec_cm(const vec3& v) {
  return rules::number_text(v.x() * 100.0) + ", " + rules::number_text(v.y() * 100.0) + ", " +
         rules::number_text(v.z() * 100.0);
}

/// spacecraft.components: each mass in range and a total > 0 (spacecraft.mass defaults to it).
void validate_component_masses(const spacecraft_model_settings& m, const report_site& site) {
  if (m.components.empty()) return;
  double total = 0.0;
  for (std::size_t i = 0; i < m.components.size(); ++i) {
    check(site, "spacecraft.components[" + std::to_string(i) + "].mass", m.components[i].mass, rules::component_mass);
    total += m.components[i].mass;
  }
  if (!(total > 0.0)) {
    throw invalid_input(site.at("spacecraft.components").describe() +
                        ": spacecraft.components: the components' total mass is 0: expected components whose masses "
                        "sum to more than 0 kg");
  }
}

/// Each component inside the body box, when both are given and spacecraft.components_inside_body.
void check_inside_body(const spacecraft_model_settings& m, const report_site& site) {
  if (!m.has_body || !m.components_inside_body) return;
  const vec3 lo = m.body_corner, hi = m.body_corner + m.body_size;
  for (std::size_t i = 0; i < m.components.size(); ++i) {
    const mass_component& k = m.components[i];
    const vec3 a = k.bounds_min(), b = k.bounds_max();
    if ((a.array() < lo.array() - 1e-9).any() || (b.array() > hi.array() + 1e-9).any()) {
      const std::string key = "spacecraft.components[" + std::to_string(i) + "]";
      throw invalid_input(site.at(key).describe() + ": " + key + ": component '" + k.name + "' spans [" + vec_cm(a) +
                          "] to [" + vec_cm(b) + "] cm, outside the body box [" + vec_cm(lo) + "] to [" + vec_cm(hi) +
                          "] cm: expected a component inside spacecraft.body (or components_inside_body: false)");
    }
  }
}

/// The values of the panels and components at their positions (their own validate() follows).
void check_parts(const spacecraft_model_settings& m, const report_site& site) {
  check_surface(site, "spacecraft.surface", m.surface, false);
  for (std::size_t i = 0; i < m.panels.size(); ++i) {
    const std::string key = "spacecraft.panels[" + std::to_string(i) + "]";
    check(site, key + ".area", m.panels[i].area, rules::area);
    check_surface(site, key, m.panels[i].surface(), true);
  }
  for (std::size_t i = 0; i < m.components.size(); ++i) {
    const mass_component& k = m.components[i];
    const std::string key = "spacecraft.components[" + std::to_string(i) + "]";
    switch (k.shape) {
      case component_shape::point_mass: break;
      case component_shape::cylinder_shell:
        check(site, key + ".radius", k.radius, rules::component_size);
        check(site, key + ".length", k.length, rules::component_size);
        break;
      case component_shape::solid_box:
      case component_shape::box_shell: check(site, key + ".box", k.size, rules::component_size); break;
    }
  }
}

void validate_spacecraft_model(const case_settings& c) {
  const spacecraft_model_settings& m = c.spacecraft_model;
  const input_location& at = m.where;
  const report_site site{c.locations, m.where};
  bool torques = false;
  for (const analysis_settings& a : c.analyses) torques = torques || analysis_info_of(a.parameters).uses_spacecraft_model;
  if (torques && !m.has_body && m.panels.empty()) {
    fail(at, "spacecraft", "'(no body, no panels)'", "has no geometry for the torque analyses",
         "spacecraft.body or spacecraft.panels");
  }
  if (m.has_body) check(site, "spacecraft.body.box", m.body_size, rules::body_size);
  check(site, "spacecraft.body.corner", m.body_corner, rules::body_position);
  check(site, "spacecraft.residual_dipole", m.residual_dipole, rules::any_dipole);
  check_parts(m, site);
  check_inside_body(m, site);
  try {
    m.surface.validate();
    for (const panel& p : m.panels) p.validate();
    for (const mass_component& k : m.components) k.validate();
  } catch (const invalid_input& e) {
    throw invalid_input(at.describe() + ": spacecraft: " + e.what());
  }
  if (!m.components.empty()) {
    double total = 0.0;
    for (const mass_component& k : m.components) total += k.mass;
    if (std::abs(c.spacecraft.mass - total) > 1e-3 * total) {
      fail(site, "spacecraft.mass", c.spacecraft.mass, rules::shown(c.spacecraft.mass, rules::mass),
           "differs from the components' total " + rules::number_text(total) + " kg",
           std::string("the sum of spacecraft.components[*].mass within 0.1 %") +
               (site.given("spacecraft.mass") ? " (or no mass)" : ""));
    }
  }
}

void validate_output(const output_settings& out, const input_location& at) {
  if (out.formats.empty()) fail(at, "output.formats", "[]", "is empty", "at least " + report_format_names.one_of());
  for (std::size_t i = 0; i < out.formats.size(); ++i) {
    const std::string key = "output.formats[" + std::to_string(i) + "]";
    for (std::size_t j = 0; j < i; ++j) {
      if (out.formats[i] == out.formats[j]) fail(at, key, quoted(to_string(out.formats[i])), "is listed twice", "each format at most once");
    }
  }
}

void validate_space_weather(const space_weather_settings& w, const input_location& where, const report_site& at) {
  const std::string key = "environment.space_weather";
  using source = space_weather_settings::source;
  switch (w.kind) {
    case source::file:
      if (w.file.empty()) fail(where, key + ".file", "''", "is empty", "default or the path of a space-weather file");
      if (!std::isnan(w.predicted_ap)) check(at, key + ".predicted_ap", w.predicted_ap, rules::geomagnetic_index);
      if (!std::isnan(w.predicted_ap) && !w.fallback_to_predictions) {
        fail(where, key + ".predicted_ap", rules::shown(w.predicted_ap, rules::geomagnetic_index),
             "is given without the fallback to predictions", "predicted_ap only with fallback_to_predictions: true");
      }
      return;
    case source::scenario:
      if (w.file.empty()) fail(at, key + ".scenario.file", "''", "is empty", "default or the path of a space-weather file");
      if (!(w.scenario.percentile >= 0.0 && w.scenario.percentile <= 100.0)) {
        fail(at, key + ".scenario.percentile", rules::number_text(w.scenario.percentile), "is out of range",
             "a percentile in [0, 100], e.g. 5, 50 or 95");
      }
      if (!std::isfinite(w.scenario.phase_shift_years)) {
        fail(at, key + ".scenario.phase_shift", rules::number_text(w.scenario.phase_shift_years), "is not finite",
             "a number of years, e.g. 5.5 years");
      }
      return;
    case source::constant:
      check(at, key + ".constant.f107", w.f107, rules::solar_flux);
      check(at, key + ".constant.f107a", w.f107a, rules::solar_flux);
      check(at, key + ".constant.ap", w.ap, rules::geomagnetic_index);
      return;
    case source::jb2008: {
      if (w.jb2008_constant) {
        const jb2008_indices& c = *w.jb2008_constant;
        const std::string k = key + ".jb2008.constant";
        for (const auto& [name, value] : {std::pair<const char*, double>{"f10", c.f10}, {"f10b", c.f10b}, {"s10", c.s10},
                                          {"s10b", c.s10b}, {"m10", c.m10}, {"m10b", c.m10b}, {"y10", c.y10},
                                          {"y10b", c.y10b}}) {
          check(at, k + "." + name, value, rules::solar_flux);
        }
        check(at, k + ".dstdtc", c.dstdtc, rules::jb2008_temperature_change);
        return;
      }
      if (w.jb2008_solfsmy.empty()) fail(where, key + ".jb2008.solfsmy", "''", "is empty", "default or the path of a SOLFSMY.TXT");
      if (w.jb2008_dtcfile.empty()) fail(where, key + ".jb2008.dtcfile", "''", "is empty", "default or the path of a DTCFILE.TXT");
      return;
    }
    case source::monthly_table: {
      check(at, key + ".ap", w.ap, rules::geomagnetic_index);
      if (w.monthly_f107.empty()) fail(where, key + ".monthly_f107", "{}", "is empty", "12 monthly F10.7 values per year");
      int previous = w.monthly_f107.begin()->first - 1;
      for (const auto& [year, values] : w.monthly_f107) {
        const std::string year_key = key + ".monthly_f107." + std::to_string(year);
        if (year != previous + 1) {
          fail(where, year_key, std::to_string(year), "does not follow " + std::to_string(previous), "consecutive years");
        }
        previous = year;
        for (std::size_t m = 0; m < values.size(); ++m) {
          check(at, year_key + "[" + std::to_string(m) + "]", values[m], rules::solar_flux);
        }
      }
      return;
    }
  }
}

}  // namespace

void environment_settings::validate() const { validate(input_locations{}); }

void environment_settings::validate(const input_locations& locations) const {
  const input_location& at = where;
  const report_site site{locations, where};
  const atmosphere_settings& a = atmosphere;
  check(site, "environment.harris_priester_exponent", a.harris_priester_exponent, rules::cosine_exponent);
  if (a.model == atmosphere_kind::simple_exponential) {
    check(site, "environment.rho0", a.rho0, rules::density);
    check(site, "environment.h0", a.h0, rules::reference_height);
    check(site, "environment.scale_height", a.scale_height, rules::scale_height);
  } else {
    const std::string problem = "is given for atmosphere " + std::string(to_string(a.model));
    const std::string expected = "rho0, h0 and scale_height only with atmosphere: simple_exponential (else 0)";
    if (a.rho0 != 0.0) fail(at, "environment.rho0", rules::shown(a.rho0, rules::density), problem, expected);
    if (a.h0 != 0.0) fail(at, "environment.h0", rules::shown(a.h0, rules::reference_height), problem, expected);
    if (a.scale_height != 0.0) {
      fail(at, "environment.scale_height", rules::shown(a.scale_height, rules::scale_height), problem, expected);
    }
  }
  if (space_weather.kind == space_weather_settings::source::jb2008 && a.model != atmosphere_kind::jb2008) {
    fail(at, "environment.space_weather.jb2008", "{...}", "is given for atmosphere " + std::string(to_string(a.model)),
         "space_weather: {jb2008: ...} only with atmosphere: jb2008");
  }
  validate_space_weather(space_weather, at, site);
}

void case_settings::validate() const {
  const input_location case_file{file, 0, 0, {}};
  if (name.empty()) fail(case_file, "name", "''", "is empty", "a case name");
  validate_orbit(orbit, locations);
  validate_propagation(propagation, locations);
  validate_events(propagation, start);
  validate_component_masses(spacecraft_model, report_site{locations, spacecraft_model.where});
  validate_spacecraft(spacecraft, report_site{locations, case_file});
  validate_forces(forces, case_file, locations);
  environment.validate(locations);
  validate_propagator_fit(*this);
  if (analyses.empty()) fail(case_file, "analyses", "[]", "is empty", "at least one analysis, e.g. propagate");
  for (std::size_t i = 0; i < analyses.size(); ++i) validate_analysis(analyses[i], i, *this);
  if (environment.space_weather.kind == space_weather_settings::source::jb2008) {
    // JB2008's indices are no F10.7 and Ap: an analysis that reads those needs a CSSI source.
    for (std::size_t i = 0; i < analyses.size(); ++i) {
      if (analysis_info_of(analyses[i].parameters).reads_f107_ap) {
        fail(environment.where, "environment.space_weather.jb2008", "{...}",
             "is given with analyses[" + std::to_string(i) + "] " + std::string(analyses[i].type()) + ", which reads F10.7 and Ap",
             "a CSSI source (default, a file, constant F10.7/Ap or monthly F10.7) for " + std::string(analyses[i].type()));
      }
    }
  }
  validate_spacecraft_model(*this);
  validate_output(output, case_file);
}

}  // namespace satforge
