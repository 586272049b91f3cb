/// @file propagate_analysis.cpp  The `propagate` analysis (see propagate_analysis.hpp).
#include "satforge/analyses/propagate_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "satforge/analyses/initial_state.hpp"
#include "case_rules.hpp"
#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/elements/keplerian.hpp"
#include "satforge/frames/geodetic.hpp"
#include "satforge/frames/transforms.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/forces/force_factory.hpp"
#include "satforge/propagation/j2_secular_propagator.hpp"
#include "satforge/propagation/kepler_propagator.hpp"
#include "satforge/propagation/numerical_propagator.hpp"
#include "satforge/propagation/sgp4.hpp"
#include "satforge/meanelements/mean_motion.hpp"

namespace satforge {
namespace {

constexpr double km = 1e3;

/// Output times [s from the case epoch]: 0, step, 2 step, ... and the duration itself.
std::vector<double> output_grid(double duration, double step) {
  std::vector<double> t;
  const auto n = static_cast<std::size_t>(std::floor(duration / step + 1e-9));
  t.reserve(n + 2);
  for (std::size_t k = 0; k <= n; ++k) t.push_back(static_cast<double>(k) * step);
  if (duration - t.back() > 1e-9 * step) t.push_back(duration);
  return t;
}

/// EOP values at t (zero without a table).
eop_values eop_at(const eop_table& eop, const epoch& t) { return eop.empty() ? eop_values{} : eop.at(t); }

report_table state_table(frame_id frame, const trajectory& orbit, const std::vector<double>& times, const eop_table& eop) {
  report_table table;
  table.name = "state_" + std::string(to_string(frame));
  table.title = "State in " + std::string(to_string(frame));
  table.columns = {{"time", "s"}, {"epoch (UTC)", ""}, {"x", "km"}, {"y", "km"}, {"z", "km"},
                   {"vx", "km/s"}, {"vy", "km/s"}, {"vz", "km/s"}};
  for (std::size_t k = 0; k < times.size(); ++k) {
    const cartesian_state s = frame == frame_id::gcrf
                                  ? orbit.states_gcrf[k]
                                  : transform(orbit.states_gcrf[k], frame_id::gcrf, frame, orbit.epochs[k], eop_at(eop, orbit.epochs[k]));
    table.rows.push_back({times[k], orbit.epochs[k].to_iso8601(time_scale::utc, 3), s.r.x() / km,
                          s.r.y() / km, s.r.z() / km, s.v.x() / km, s.v.y() / km, s.v.z() / km});
  }
  return table;
}

/// The EOP table a case asks for ("default", "none" or a path).
eop_table case_eop(const propagation_settings& p) {
  if (p.eop == "none") return {};
  const std::string path = p.eop == "default" ? data_directory() + "/eop/EOP-All.csv" : p.eop;
  try {
    return eop_table::load(path);
  } catch (const invalid_input& e) {
    throw invalid_input(p.where.describe() + ": propagation.eop: value '" + p.eop + "': " + e.what());
  }
}

}  // namespace

report_section run_propagate_analysis(const case_settings& settings,
                                      const propagate_analysis_settings& analysis,
                                      analysis_context& context) {
  const propagation_settings& prop = settings.propagation;
  const double gm = settings.orbit.gm;
  cartesian_state initial = initial_state_gcrf(settings.orbit, settings.start);
  std::vector<double> times = output_grid(prop.duration, prop.step);
  const eop_table eop = case_eop(prop);

  report_section section;
  trajectory orbit;
  orbit.epochs.reserve(times.size());
  orbit.states_gcrf.reserve(times.size());
  if (prop.propagator == "kepler") {
    section.title = "Propagation (kepler, two-body)";
    section.scalars.push_back({"propagator", std::string("kepler (universal variables)"), "",
                               "Vallado, Fundamentals of Astrodynamics 4th ed., Algorithm 8"});
    for (double t : times) {
      orbit.epochs.push_back(settings.start + t);
      orbit.states_gcrf.push_back(propagate_kepler(initial, t, gm));
    }
    section.notes.push_back("Two-body motion only: no perturbations (propagator: numerical adds them).");
  } else if (prop.propagator == "j2_secular") {
    section.title = "Propagation (j2_secular, mean elements)";
    section.scalars.push_back({"propagator", std::string("secular J2 drift of mean elements"), "",
                               "Vallado 4th ed. eq. 9-41"});
    const j2_secular_propagator j2(cartesian_to_keplerian(initial, gm), gm);
    for (double t : times) {
      orbit.epochs.push_back(settings.start + t);
      orbit.states_gcrf.push_back(j2.state_at(t));
    }
    section.scalars.push_back({"RAAN drift", j2.rates().raan / deg * 86400.0, "deg/day", "secular, J2"});
    section.scalars.push_back({"argument of periapsis drift", j2.rates().argument_of_periapsis / deg * 86400.0, "deg/day", "secular, J2"});
    section.notes.push_back("The initial orbit is taken as MEAN elements; the states are those of the mean elements.");
  } else if (prop.propagator == "numerical") {
    section.title = "Propagation (numerical)";
    const environment_settings& env = settings.environment;
    if (settings.forces.drag.enabled && atmosphere_uses_space_weather(env.atmosphere.model)) {
      // A date outside the space weather is reported before propagating, naming the date and the file.
      try {
        check_space_weather_covers(*make_space_weather(env.space_weather), settings.start, settings.start + prop.duration);
      } catch (const invalid_input& e) {
        throw invalid_input(env.where.describe() + ": environment.space_weather: " + e.what() +
                            ": expected space weather covering the propagation (" +
                            settings.start.to_iso8601(time_scale::utc, 0) + " to " +
                            (settings.start + prop.duration).to_iso8601(time_scale::utc, 0) +
                            " and 3 days before), fallback_to_predictions: true, or constant or monthly indices");
      }
    }
    if (settings.forces.drag.enabled && env.atmosphere.model == case_rules::jb2008_model) {
      // The same for JB2008's own indices: SOLFSMY.TXT up to 5 days back (Y10), DTCFILE.TXT hourly.
      const epoch end = settings.start + prop.duration;
      try {
        check_jb2008_covers(make_jb2008_atmosphere(env.space_weather), settings.start, end);
      } catch (const invalid_input& e) {
        throw invalid_input(env.where.describe() + ": environment.space_weather: " + e.what() +
                            ": expected readable SOLFSMY.TXT and DTCFILE.TXT covering the propagation (" +
                            settings.start.to_iso8601(time_scale::utc, 0) + " to " + end.to_iso8601(time_scale::utc, 0) +
                            " and 5 days before), other files ({jb2008: {solfsmy: <path>, dtcfile: <path>}}) or "
                            "constant indices ({jb2008: {constant: {...}}})");
      }
    }
    const built_force_model model = make_force_model(settings.forces, settings.spacecraft, env.atmosphere, env.space_weather);
    numerical_propagator_settings ns;
    ns.form = prop.equations == "cowell"  ? equations_form::cowell
              : prop.equations == "encke" ? equations_form::encke
                                          : equations_form::modified_equinoctial;
    ns.position_tolerance = prop.position_tolerance;
    ns.central_gm = model.central_gm;
    numerical_propagator<force_model_set> propagator(
        model.forces, ns,
        make_environment(eop, settings.forces.ephemeris, model.forces.requirements(), settings.start,
                         settings.start + prop.duration));
    const numerical_propagation_result r = propagator.propagate(settings.start, initial, settings.spacecraft.mass, times);
    for (std::size_t k = 0; k < r.times.size(); ++k) {
      orbit.epochs.push_back(settings.start + r.times[k]);
      orbit.states_gcrf.push_back(r.states_gcrf[k]);
    }
    section.scalars.push_back({"propagator", std::string("numerical, CVODE Adams, ") +
                               (ns.form == equations_form::cowell  ? "Cowell"
                                : ns.form == equations_form::encke ? "Encke"
                                                                   : "modified equinoctial elements"), "",
                               "SUNDIALS CVODE 6.4; Walker et al. 1985 for the equinoctial form"});
    section.scalars.push_back({"position tolerance", ns.position_tolerance, "m", ""});
    section.scalars.push_back({"integrator steps", static_cast<double>(r.statistics.steps), "", ""});
    section.scalars.push_back({"right-hand-side evaluations", static_cast<double>(r.statistics.rhs_evaluations), "", ""});
    section.scalars.push_back({"final mass", r.final_mass, "kg", ""});
    for (const std::string& line : model.description) section.notes.push_back("Force model: " + line + ".");
  } else if (prop.propagator == "sgp4") {
    const tle& set = settings.orbit.tle_set;
    const sgp4_gravity_model gravity = parse_sgp4_gravity_model(prop.sgp4_constants);
    const sgp4_opsmode mode = prop.sgp4_opsmode == "afspc" ? sgp4_opsmode::afspc : sgp4_opsmode::improved;
    const sgp4_propagator sgp4(to_sgp4_elements(set), gravity, mode);
    section.title = "Propagation (sgp4, TLE mean elements)";
    section.scalars.push_back({"propagator", std::string(sgp4.model().deep_space ? "SDP4 (deep space)" : "SGP4 (near Earth)") +
                                                 ", constants " + prop.sgp4_constants + ", opsmode " + prop.sgp4_opsmode,
                               "", "Hoots & Roehrich, Spacetrack Report #3; Vallado et al., AIAA 2006-6753"});
    section.scalars.push_back({"TLE", settings.orbit.tle_source, "", ""});
    section.scalars.push_back({"catalogue number", static_cast<double>(set.catalog_number), "", ""});
    if (!set.name.empty()) section.scalars.push_back({"satellite name", set.name, "", ""});
    section.scalars.push_back({"element epoch", sgp4.element_epoch().to_iso8601(time_scale::utc, 6), "", "UTC"});
    section.scalars.push_back({"mean motion (Kozai)", set.mean_motion_rev_day, "rev/day", "TLE"});
    const double n_brouwer = brouwer_from_kozai_mean_motion(set.mean_motion_rev_day * 2.0 * pi / 86400.0, set.eccentricity,
                                                            set.inclination_deg * deg, sgp4_mean_motion_gravity(gravity));
    section.scalars.push_back({"mean motion (Brouwer)", n_brouwer * 86400.0 / (2.0 * pi), "rev/day", "Spacetrack Report #3 sec. 6"});
    section.scalars.push_back({"B*", set.bstar, "1/Earth radii", "TLE"});
    std::size_t k = 0;
    for (; k < times.size(); ++k) {
      const epoch at = settings.start + times[k];
      const sgp4_frame_state s = sgp4.state_at(at, frame_id::gcrf, eop_at(eop, at));
      if (s.status != sgp4_status::ok) {
        section.notes.push_back("SGP4 stopped at " + at.to_iso8601(time_scale::utc, 3) + " (t = " +
                                std::to_string(times[k]) + " s): " + std::string(to_string(s.status)) +
                                " (error code " + std::to_string(static_cast<int>(s.status)) +
                                "); the tables end at the last valid time.");
        break;
      }
      orbit.epochs.push_back(at);
      orbit.states_gcrf.push_back(s.state);
    }
    times.resize(k);
    if (orbit.states_gcrf.empty()) {
      throw invalid_input(settings.orbit.where.describe() + ": orbit.tle: SGP4 cannot evaluate the element set at the start " +
                          settings.start.to_iso8601(time_scale::utc, 3) + "; expected a start epoch where it is in orbit");
    }
    initial = orbit.states_gcrf.front();  // the state of the chosen constants and mode
    section.notes.push_back("SGP4 states are TEME, converted to GCRF through PEF and ITRF (GMST 1982, polar motion; "
                            "AIAA 2006-6753 appendix C) with the case's Earth orientation parameters.");
  } else {
    throw invalid_input(prop.where.describe() + ": propagation.propagator: value '" + prop.propagator +
                        "' is not available: expected kepler, numerical, j2_secular or sgp4");
  }
  section.scalars.push_back({"start epoch", settings.start.to_iso8601(time_scale::utc, 3), "", ""});
  section.scalars.push_back({"duration", prop.duration, "s", ""});
  section.scalars.push_back({"output step", prop.step, "s", ""});
  section.scalars.push_back({"central body GM", gm / 1e9, "km^3/s^2", ""});

  // Conservation along the grid: the analytic propagator should keep both to round-off.
  const double energy0 = specific_energy(initial, gm);
  const vec3 h0 = initial.r.cross(initial.v);
  double energy_drift = 0.0, momentum_drift = 0.0;
  for (const cartesian_state& s : orbit.states_gcrf) {
    energy_drift = std::max(energy_drift, std::abs(specific_energy(s, gm) - energy0) / std::abs(energy0));
    momentum_drift = std::max(momentum_drift, (s.r.cross(s.v) - h0).norm() / h0.norm());
  }

  const keplerian_elements el = cartesian_to_keplerian(initial, gm);
  const double a = el.semi_major_axis();
  section.scalars.push_back({"semi-major axis", a / km, "km", "osculating, GCRF, at the start epoch"});
  section.scalars.push_back({"semi-latus rectum", el.semi_latus_rectum / km, "km", ""});
  section.scalars.push_back({"eccentricity", el.eccentricity, "", ""});
  section.scalars.push_back({"inclination", el.inclination / deg, "deg", ""});
  section.scalars.push_back({"RAAN", el.raan / deg, "deg", ""});
  section.scalars.push_back({"argument of periapsis", el.argument_of_periapsis / deg, "deg", ""});
  section.scalars.push_back({"true anomaly", el.true_anomaly / deg, "deg", ""});
  section.scalars.push_back({"periapsis altitude", (periapsis_radius(el) - constants::earth_radius) / km, "km",
                             "above the EGM96 reference radius 6378.1363 km"});
  if (el.eccentricity < 1.0) {
    section.scalars.push_back({"apoapsis altitude", (apoapsis_radius(el) - constants::earth_radius) / km, "km", ""});
    section.scalars.push_back({"orbital period", orbital_period(el, gm) / 60.0, "min", ""});
  }
  section.scalars.push_back({"specific orbital energy", energy0 / 1e6, "km^2/s^2", ""});
  if (prop.propagator == "kepler") {  // two-body invariants: constant to round-off
    section.scalars.push_back({"max relative energy drift", energy_drift, "", "over the output grid"});
    section.scalars.push_back({"max relative angular momentum drift", momentum_drift, "", "over the output grid"});
  }
  section.scalars.push_back({"output rows", static_cast<double>(times.size()), "", ""});

  for (frame_id frame : analysis.frames) section.tables.push_back(state_table(frame, orbit, times, eop));

  const bool needs_itrf = analysis.geodetic ||
                          std::find(analysis.frames.begin(), analysis.frames.end(), frame_id::itrf) != analysis.frames.end();
  if (analysis.geodetic) {
    report_table geo;
    geo.name = "geodetic";
    geo.title = "Geodetic coordinates (WGS-84)";
    geo.columns = {{"time", "s"}, {"latitude", "deg"}, {"longitude", "deg"}, {"height", "km"}};
    for (std::size_t k = 0; k < times.size(); ++k) {
      const cartesian_state s_itrf = transform(orbit.states_gcrf[k], frame_id::gcrf, frame_id::itrf, orbit.epochs[k], eop_at(eop, orbit.epochs[k]));
      const geodetic_coordinates g = itrf_to_geodetic(s_itrf.r);
      geo.rows.push_back({times[k], g.latitude / deg, g.longitude / deg, g.height / km});
    }
    section.tables.push_back(std::move(geo));
  }
  if (needs_itrf) {
    section.notes.push_back(eop.empty() ? "ITRF with zero Earth orientation parameters (UT1 = UTC, no polar motion, no CIP offsets)."
                                        : "ITRF with the Earth orientation parameters of " + eop.source() + ".");
  }
  if (analysis.elements) {
    report_table elements;
    elements.name = "elements";
    elements.title = "Osculating Keplerian elements (GCRF)";
    elements.columns = {{"time", "s"}, {"semi-major axis", "km"}, {"eccentricity", ""}, {"inclination", "deg"},
                        {"RAAN", "deg"}, {"argument of periapsis", "deg"}, {"true anomaly", "deg"}};
    for (std::size_t k = 0; k < times.size(); ++k) {
      const keplerian_elements e = cartesian_to_keplerian(orbit.states_gcrf[k], gm);
      elements.rows.push_back({times[k], e.semi_major_axis() / km, e.eccentricity, e.inclination / deg,
                               e.raan / deg, e.argument_of_periapsis / deg, e.true_anomaly / deg});
    }
    section.tables.push_back(std::move(elements));
  }
  context.orbit = std::move(orbit);
  return section;
}

}  // namespace satforge
