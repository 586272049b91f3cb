/// @file disturbance_torques_analysis.cpp  The `disturbance_torques` analysis
/// (disturbance_torques_analysis.hpp).
#include "satforge/analyses/disturbance_torques_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "satforge/analyses/initial_state.hpp"
#include "satforge/analyses/case_trajectory.hpp"
#include "satforge/analyses/report_ids.hpp"
#include "settings_checks.hpp"
#include "satforge/attitude/torque_statistics.hpp"
#include "satforge/attitude/worst_case_torques.hpp"
#include "../core/number_text.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/elements/keplerian.hpp"
#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/frames/earth_orientation_cache.hpp"
#include "satforge/magnetic/igrf.hpp"
#include "satforge/spacecraft/box_panels.hpp"
#include "satforge/spacecraft/mass_model.hpp"

namespace satforge {
namespace {

constexpr double cm = 0.01;

const auto g4 = text_detail::significant_digits<4>;

std::string year_text(double year) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%.3f", year);
  return buf;
}

std::string cm_text(const vec3& v) { return "(" + g4(v.x() / cm) + ", " + g4(v.y() / cm) + ", " + g4(v.z() / cm) + ") cm"; }

/// GCRF -> ITRF at each sample with the case's EOP (interpolated: frames/earth_orientation_cache.hpp).
std::vector<mat3> earth_rotations(const trajectory& orbit, const eop_table& eop) {
  earth_orientation_cache earth(eop);
  std::vector<mat3> m;
  m.reserve(orbit.epochs.size());
  for (const epoch& t : orbit.epochs) m.push_back(earth.gcrf_to_itrf(t));
  return m;
}

/// |B| [T] of IGRF-14 at each sample (|B| is the same in any axes: evaluated in ITRF).
std::vector<double> field_along(const igrf_model& igrf, const trajectory& orbit, const std::vector<mat3>& to_itrf) {
  std::vector<double> b;
  b.reserve(orbit.epochs.size());
  for (std::size_t k = 0; k < orbit.epochs.size(); ++k) {
    b.push_back(igrf.field_itrf(to_itrf[k] * orbit.states_gcrf[k].r, orbit.epochs[k]).norm());
  }
  return b;
}

void add_field_scalars(report_section& section, const std::vector<double>& b, const epoch& start, double orbits) {
  const auto [lo, hi] = std::minmax_element(b.begin(), b.end());
  const std::string over = "IGRF-14 |B| along the orbit over " + g4(orbits) + " orbits from " +
                           start.to_iso8601(time_scale::utc, 0) + " (decimal year " + year_text(igrf_decimal_year(start)) + ")";
  section.scalars.push_back({"geomagnetic field min", *lo, "T", over + " = " + g4(*lo * 1e4) + " G"});
  section.scalars.push_back({"geomagnetic field max", *hi, "T", over + " = " + g4(*hi * 1e4) + " G"});
}

}  // namespace

case_torque_spacecraft torque_spacecraft_of(const case_settings& settings) {
  const spacecraft_model_settings& m = settings.spacecraft_model;
  case_torque_spacecraft out;
  surface_properties surface = m.surface;
  surface.drag_coefficient = settings.spacecraft.drag_coefficient;
  if (m.has_body) {
    out.model.panels = box_panels(m.body_size.x(), m.body_size.y(), m.body_size.z(), m.body_corner, surface);
    out.notes.push_back("Geometry: the six faces of the body box " + g4(m.body_size.x() / cm) + " x " +
                        g4(m.body_size.y() / cm) + " x " + g4(m.body_size.z() / cm) + " cm from corner " +
                        cm_text(m.body_corner) + ", C_D " + g4(surface.drag_coefficient) + ", absorptivity " +
                        g4(surface.absorptivity) + ", specular " + g4(surface.specular_reflectivity) + ", diffuse " +
                        g4(surface.diffuse_reflectivity) + ".");
  }
  out.model.panels.insert(out.model.panels.end(), m.panels.begin(), m.panels.end());
  if (!m.panels.empty()) out.notes.push_back("Geometry: " + std::to_string(m.panels.size()) + " further panel(s) (spacecraft.panels).");
  out.notes.push_back("Panels shadowing one another are not modelled (exact for a convex body such as a box).");
  try {
    if (!m.components.empty()) {
      mass_model_options options;
      options.check_envelope = m.has_body && m.components_inside_body;
      options.envelope = {m.body_corner, m.body_corner + m.body_size};
      out.model.mass = mass_properties_of(m.components, options);
      out.notes.push_back("Mass properties from " + std::to_string(m.components.size()) + " components: " +
                          g4(out.model.mass.mass) + " kg, centre of mass " + cm_text(out.model.mass.centre_of_mass) + ".");
    } else if (m.has_body) {
      out.model.mass = solid_box("body", settings.spacecraft.mass, m.body_size, m.body_corner + 0.5 * m.body_size).properties();
      out.notes.push_back("Mass properties: no components, the body box as a uniform solid of " +
                          g4(settings.spacecraft.mass) + " kg (centre of mass at its centre).");
    } else {
      throw invalid_input(m.where.describe() +
                          ": spacecraft: the torque analyses need the mass distribution, but the case gives neither "
                          "components nor a body: expected spacecraft.components or spacecraft.body");
    }
  } catch (const invalid_input& e) {
    const std::string what = e.what();
    if (what.rfind(m.where.describe(), 0) == 0) throw;
    throw invalid_input(m.where.describe() + ": spacecraft: " + what);
  }
  out.model.residual_dipole = m.residual_dipole;
  return out;
}

torque_sampling torque_sampling_of(const case_settings& settings, double orbits, double step) {
  const cartesian_state initial = initial_state_gcrf(settings.orbit, settings.start);
  const keplerian_elements el = cartesian_to_keplerian(initial, settings.orbit.gm);
  if (!(el.eccentricity < 1.0)) {
    throw invalid_input(settings.orbit.where.describe() +
                        ": orbit: the torque analyses need a closed orbit (e < 1), but e = " + g4(el.eccentricity) +
                        ": expected an elliptical or circular orbit");
  }
  torque_sampling out;
  out.period = orbital_period(el, settings.orbit.gm);
  const double duration = orbits * out.period;
  out.times = output_grid(duration, std::min(step, duration));
  return out;
}

void analysis_entry<disturbance_torques_settings>::request(const disturbance_torques_settings& analysis,
                                                           const case_settings& settings, std::vector<double>& times) {
  const torque_sampling sampling = torque_sampling_of(settings, analysis.orbits, analysis.step);
  times.insert(times.end(), sampling.times.begin(), sampling.times.end());
}

report_section analysis_entry<disturbance_torques_settings>::run(const disturbance_torques_settings& analysis,
                                                                 analysis_context& context) {
  const case_settings& settings = context.settings();
  const bool history = analysis.mode == torque_analysis_mode::time_history;
  report_section section;
  section.title = history ? "Disturbance torques (time history)" : "Disturbance torques (worst case)";
  const case_torque_spacecraft sc = torque_spacecraft_of(settings);
  for (const std::string& a : analysis.assumptions) section.notes.push_back("Assumption (case): " + a);
  section.notes.insert(section.notes.end(), sc.notes.begin(), sc.notes.end());
  const torque_sampling sampling = torque_sampling_of(settings, analysis.orbits, analysis.step);
  const double period = sampling.period;
  std::string end_note;
  const trajectory orbit = context.trajectory().sample(sampling.times, &end_note);
  if (orbit.states_gcrf.size() < 2) {
    throw invalid_input(context.analysis_key() + ": the case's trajectory ends before the torque samples (" + end_note +
                        "): expected a trajectory over " + g4(analysis.orbits) + " orbits");
  }
  section.notes.push_back("Orbit: the case's trajectory, " + context.trajectory().description().summary + ", over " +
                          g4(analysis.orbits) + " orbits (period " + g4(period / 60.0) + " min) every " +
                          g4(analysis.step) + " s, " + std::to_string(orbit.epochs.size()) + " samples.");
  if (!end_note.empty()) section.notes.push_back("The trajectory ends early: " + end_note + ".");
  auto igrf = std::make_shared<const igrf_model>(igrf_model::load_default());
  const std::vector<mat3> to_itrf = earth_rotations(orbit, context.eop());
  const std::vector<double> b = field_along(*igrf, orbit, to_itrf);
  // The case's environment: the model and its space weather, by the one atmosphere factory.
  const auto [atmosphere_model, atmosphere_text] =
      with_atmosphere(settings.environment.atmosphere, settings.environment.space_weather,
                      [](auto model, const std::string& description) {
                        return std::make_pair(shared_atmosphere::of(std::move(model)), description);
                      });

  disturbance_torque_result result;
  result.mode = analysis.mode;
  result.orbit_period = period;
  result.field_min = *std::min_element(b.begin(), b.end());
  result.field_max = *std::max_element(b.begin(), b.end());
  result.mass = sc.model.mass;

  section.scalars.push_back({"mode", std::string(to_string(analysis.mode)), "", ""});
  section.scalars.push_back({"mass", sc.model.mass.mass, "kg", ""});
  for (int i = 0; i < 3; ++i) {
    section.scalars.push_back({std::string("centre of mass ") + "xyz"[i], sc.model.mass.centre_of_mass(i) / cm, "cm", "body axes"});
  }
  for (int i = 0; i < 3; ++i) {
    section.scalars.push_back({"principal moment " + std::to_string(i + 1), sc.model.mass.principal_moments(i), "kg m^2",
                               i == 0 ? "about the centre of mass, ascending" : ""});
  }
  section.scalars.push_back({"orbital period", period / 60.0, "min", "osculating at the case epoch"});
  add_field_scalars(section, b, settings.start, analysis.orbits);

  if (!history) {
    worst_case_inputs in;
    in.panels = sc.model.panels;
    in.mass = sc.model.mass;
    in.residual_dipole = sc.model.residual_dipole;
    in.gm = settings.orbit.gm;
    double r_min = std::numeric_limits<double>::infinity(), v_max = 0.0, rho_max = 0.0;
    for (std::size_t k = 0; k < orbit.epochs.size(); ++k) {
      const cartesian_state& s = orbit.states_gcrf[k];
      r_min = std::min(r_min, s.r.norm());
      v_max = std::max(v_max, s.v.norm());
      if (analysis.density == 0.0) {
        rho_max = std::max(rho_max, atmosphere_model.density(orbit.epochs[k], to_itrf[k] * s.r));
      }
    }
    in.orbit_radius = r_min;
    in.speed = v_max;
    in.density = analysis.density > 0.0 ? analysis.density : rho_max;
    in.velocity_direction = analysis.velocity_direction;
    in.drag_area = analysis.drag_area;
    in.solar_pressure = analysis.solar_pressure;
    in.sun_direction = analysis.sun_direction;
    in.srp_area = analysis.srp_area;
    in.gravity_gradient_angle = analysis.gravity_gradient_angle;
    in.field_max = result.field_max;
    in.normal_arm = analysis.torque_arm == torque_arm_convention::normal;
    const worst_case_budget budget = compute_worst_case_torques(in);
    result.worst_case = budget;

    section.scalars.push_back({"lowest orbit radius", r_min / 1e3, "km", "altitude " + g4((r_min - constants::earth_radius) / 1e3) + " km"});
    section.scalars.push_back({"flow speed", v_max / 1e3, "km/s",
                               "the highest inertial speed on the orbit; the atmosphere's rotation (+/- up to 0.5 km/s) "
                               "is neglected"});
    section.scalars.push_back({"density", in.density, "kg/m^3",
                               analysis.density > 0.0 ? std::string("as given")
                                                      : "the highest on the orbit, " + atmosphere_text});
    report_table table;
    table.name = "worst_case_torques";
    table.title = "Worst-case disturbance torques (hand budget)";
    table.columns = {{"torque", "", "source"}, {"force", "N"},       {"area", "m^2"},
                     {"arm", "cm"},          {"torque", "N m"},
                     {"panel model |arm x F|", "N m", "panel_model_torque"},
                     {"published", "N m"},   {"computed / published", "", "computed_over_published"}};
    for (const disturbance_torque kind : disturbance_torques) {
      const worst_case_torque* w = &budget.line(kind);
      report_value published = std::string("-"), ratio = std::string("-");
      for (const auto& [compared, value] : analysis.compare) {
        if (compared == kind) {
          published = value;
          if (value > 0.0) ratio = w->torque / value;
        }
      }
      const bool panel_line = kind == disturbance_torque::aerodynamic || kind == disturbance_torque::solar_radiation;
      table.rows.push_back({w->name, panel_line ? report_value(w->force) : report_value(std::string("-")),
                            panel_line ? report_value(w->area) : report_value(std::string("-")),
                            panel_line ? report_value(w->arm.norm() / cm) : report_value(std::string("-")), w->torque,
                            panel_line ? report_value(w->torque_vector.norm()) : report_value(std::string("-")),
                            published, ratio});
      section.scalars.push_back({w->name + " torque", w->torque, "N m", ""});
      if (panel_line) {
        section.scalars.push_back({w->name + " force", w->force, "N", ""});
        section.scalars.push_back({w->name + " arm", w->arm.norm() / cm, "cm", "|CP - CM|"});
      }
      for (const std::string& a : w->assumptions) section.notes.push_back(w->name + ": " + a + ".");
    }
    // The published total only when all four torques are compared (else the sums differ in kind).
    double published_total = 0.0;
    for (const auto& entry : analysis.compare) published_total += entry.second;
    const bool all_four = analysis.compare.size() == 4;
    table.rows.push_back({std::string("total"), std::string("-"), std::string("-"), std::string("-"), budget.total,
                          std::string("-"), all_four ? report_value(published_total) : report_value(std::string("-")),
                          all_four && published_total > 0.0 ? report_value(budget.total / published_total)
                                                            : report_value(std::string("-"))});
    section.scalars.push_back({"total worst-case torque", budget.total, "N m", "sum of the four, all at their worst at once"});
    section.tables.push_back(std::move(table));
    if (!analysis.compare_source.empty()) section.notes.push_back("Published values: " + analysis.compare_source + ".");
  } else {
    torque_environment env;
    env.atmosphere = atmosphere_model;
    env.field = igrf;
    env.solar_pressure_1au = analysis.solar_pressure;
    env.eclipse = analysis.eclipse;
    env.gm = settings.orbit.gm;
    const torque_history h = compute_torque_history(orbit.epochs, orbit.states_gcrf, analysis.attitude, sc.model, env);
    section.scalars.push_back({"attitude", std::string(to_string(analysis.attitude.profile)), "",
                               analysis.attitude.profile == attitude_profile::nadir
                                   ? "body x along-track, z to nadir, y = -orbit normal (CCSDS LVLH)"
                                   : ""});
    section.notes.push_back("Aerodynamic: " + atmosphere_text +
                            ", wind of the atmosphere co-rotating with the Earth. SRP: " + g4(analysis.solar_pressure) +
                            " N/m^2 at 1 au" + (analysis.eclipse ? ", Earth's conical shadow" : ", no eclipse") +
                            ". Magnetic: residual dipole in IGRF-14. Earth orientation: zero EOP.");
    report_table summary;
    summary.name = "torque_statistics";
    summary.title = "Torque statistics per body axis over " + std::to_string(static_cast<int>(std::floor(analysis.orbits + 1e-9))) +
                    " whole orbits";
    summary.columns = {{"torque", "", "source"}, {"axis", ""}, {"max |T|", "N m", "max_abs"}, {"RMS", "N m"},
                       {"secular torque", "N m"},
                       {"secular momentum per orbit", "N m s"}, {"cyclic momentum", "N m s"}};
    const std::pair<const char*, const std::vector<vec3>*> parts[] = {
        {"aerodynamic", &h.aerodynamic}, {"solar radiation", &h.solar_radiation}, {"gravity gradient", &h.gravity_gradient},
        {"magnetic", &h.magnetic}, {"total", &h.total}};
    for (const auto& [name, values] : parts) {
      const torque_statistics st = compute_torque_statistics(h.times, *values, period);
      for (int i = 0; i < 3; ++i) {
        summary.rows.push_back({std::string(name), std::string(1, "xyz"[i]), st.max_abs(i), st.rms(i), st.secular_torque(i),
                                st.secular_momentum_per_orbit(i), st.cyclic_momentum(i)});
      }
      section.scalars.push_back({std::string(name) + " max |T|", st.max_magnitude, "N m", "over every sample",
                                 derive_report_id(name) + "_max_magnitude"});
      if (values == &h.total) result.total = st;
    }
    section.tables.push_back(std::move(summary));
    report_table series;
    series.name = "torque_history";
    series.title = "Disturbance torques along the orbit (body axes)";
    series.columns = {{"time", "s"}, {"aero x", "N m"}, {"aero y", "N m"}, {"aero z", "N m"}, {"srp x", "N m"},
                      {"srp y", "N m"}, {"srp z", "N m"}, {"gg x", "N m"}, {"gg y", "N m"}, {"gg z", "N m"},
                      {"mag x", "N m"}, {"mag y", "N m"}, {"mag z", "N m"}, {"density", "kg/m^3"},
                      {"sunlit fraction", ""}, {"|B|", "T", "field_magnitude"}};
    for (std::size_t k = 0; k < h.times.size(); ++k) {
      series.rows.push_back({h.times[k], h.aerodynamic[k].x(), h.aerodynamic[k].y(), h.aerodynamic[k].z(),
                             h.solar_radiation[k].x(), h.solar_radiation[k].y(), h.solar_radiation[k].z(),
                             h.gravity_gradient[k].x(), h.gravity_gradient[k].y(), h.gravity_gradient[k].z(),
                             h.magnetic[k].x(), h.magnetic[k].y(), h.magnetic[k].z(), h.density[k],
                             h.sunlit_fraction[k], h.field_magnitude[k]});
    }
    section.tables.push_back(std::move(series));
  }
  context.torques = std::move(result);
  return section;
}

using settings_checks::check;
using settings_checks::fail;
using settings_checks::quoted;
using settings_checks::report_site;
namespace rules = case_rules;

void analysis_entry<disturbance_torques_settings>::validate(const disturbance_torques_settings& t, const analysis_check& c) {
  const input_location& at = c.where;
  const report_site site{c.settings.locations, c.where};
  const std::string& key = c.key;
  check(site, key + ".density", t.density, rules::worst_density);
  check(site, key + ".solar_pressure", t.solar_pressure, rules::solar_pressure);
  check(site, key + ".velocity_direction", t.velocity_direction, rules::direction_component);
  check(site, key + ".sun_direction", t.sun_direction, rules::direction_component);
  check(site, key + ".drag_area", t.drag_area, rules::reference_area);
  check(site, key + ".srp_area", t.srp_area, rules::reference_area);
  check(site, key + ".gravity_gradient_angle", t.gravity_gradient_angle, rules::tilt_angle);
  check(site, key + ".orbits", t.orbits, rules::orbit_count);
  if (t.mode == torque_analysis_mode::time_history && t.orbits < 1.0) {
    fail(site, key + ".orbits", t.orbits, rules::number_text(t.orbits), "is less than one orbit",
         "at least 1 orbit for mode time_history (the statistics are over whole orbits)");
  }
  check(site, key + ".step", t.step, rules::history_step);
  for (std::size_t i = 0; i < t.compare.size(); ++i) {
    const std::string name(to_string(t.compare[i].first));
    for (std::size_t j = 0; j < i; ++j) {
      if (t.compare[j].first == t.compare[i].first) {
        fail(at, key + ".compare." + name, quoted(name), "is compared twice", "each torque at most once");
      }
    }
    check(site, key + ".compare." + name, t.compare[i].second, rules::compared_torque);
  }
}

}  // namespace satforge
