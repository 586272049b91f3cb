/// @file case_propagator.cpp  The case's propagator: one factory over Kepler, J2 secular, SGP4
/// and numerical propagation (see case_propagator.hpp).
#include "satforge/analyses/case_propagator.hpp"

#include "satforge/analyses/initial_state.hpp"
#include "satforge/analyses/numerical_setup.hpp"
#include "satforge/propagation/event_factory.hpp"
#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/elements/keplerian.hpp"
#include "satforge/meanelements/mean_motion.hpp"
#include "satforge/propagation/j2_secular_propagator.hpp"
#include "satforge/propagation/kepler_propagator.hpp"
#include "satforge/propagation/sgp4.hpp"

namespace satforge {
namespace {

/// Evaluations of an analytic model at each time, ending at the first it cannot evaluate.
propagated_samples evaluate_each(const case_propagator& p, const std::vector<double>& times) {
  propagated_samples out;
  out.times.reserve(times.size());
  out.states_gcrf.reserve(times.size());
  for (double t : times) {
    std::string why;
    const std::optional<cartesian_state> s = p.state_at(t, &why);
    if (!s) {
      out.end_note = why;
      break;
    }
    out.times.push_back(t);
    out.states_gcrf.push_back(*s);
  }
  return out;
}

class kepler_case_propagator final : public case_propagator {
 public:
  explicit kepler_case_propagator(const case_settings& c) : m_gm(c.orbit.gm) {
    m_initial = initial_state_gcrf(c.orbit, c.start);
    m_description.title = "kepler, two-body";
    m_description.summary = "kepler (two-body, universal variables)";
    m_description.scalars.push_back({"propagator", std::string("kepler (universal variables)"), "",
                                     "Vallado, Fundamentals of Astrodynamics 4th ed., Algorithm 8"});
    m_description.notes.push_back("Two-body motion only: no perturbations (propagator: numerical adds them).");
  }
  bool analytic() const override { return true; }
  std::optional<cartesian_state> state_at(double t, std::string*) const override {
    return propagate_kepler(m_initial, t, m_gm);
  }
  propagated_samples propagate(const std::vector<double>& times) const override { return evaluate_each(*this, times); }

 private:
  double m_gm;
};

class j2_secular_case_propagator final : public case_propagator {
 public:
  explicit j2_secular_case_propagator(const case_settings& c)
      : m_j2(cartesian_to_keplerian(initial_state_gcrf(c.orbit, c.start), c.orbit.gm), c.orbit.gm) {
    m_initial = initial_state_gcrf(c.orbit, c.start);
    m_description.title = "j2_secular, mean elements";
    m_description.summary = "j2_secular (secular J2 drift of the mean elements)";
    m_description.scalars.push_back({"propagator", std::string("secular J2 drift of mean elements"), "",
                                     "Vallado 4th ed. eq. 9-41"});
    m_description.scalars.push_back({"RAAN drift", m_j2.rates().raan / deg * 86400.0, "deg/day", "secular, J2"});
    m_description.scalars.push_back(
        {"argument of periapsis drift", m_j2.rates().argument_of_periapsis / deg * 86400.0, "deg/day", "secular, J2"});
    m_description.notes.push_back("The initial orbit is taken as MEAN elements; the states are those of the mean elements.");
  }
  bool analytic() const override { return true; }
  std::optional<cartesian_state> state_at(double t, std::string*) const override { return m_j2.state_at(t); }
  propagated_samples propagate(const std::vector<double>& times) const override { return evaluate_each(*this, times); }

 private:
  j2_secular_propagator m_j2;
};

class sgp4_case_propagator final : public case_propagator {
 public:
  sgp4_case_propagator(const case_settings& c, const eop_table& eop)
      : m_start(c.start),
        m_eop(eop),
        m_sgp4(to_sgp4_elements(c.orbit.tle_set), c.propagation.sgp4_constants, c.propagation.sgp4_opsmode) {
    const tle& set = c.orbit.tle_set;
    const propagation_settings& prop = c.propagation;
    const sgp4_gravity_model gravity = prop.sgp4_constants;
    std::string why;
    const std::optional<cartesian_state> first = state_at(0.0, &why);
    if (!first) {
      throw invalid_input(c.orbit.where.describe() + ": orbit.tle: SGP4 cannot evaluate the element set at the start " +
                          c.start.to_iso8601(time_scale::utc, 3) + " (" + why +
                          "); expected a start epoch where it is in orbit");
    }
    m_initial = *first;  // the state of the chosen constants and mode
    propagator_description& d = m_description;
    d.title = "sgp4, TLE mean elements";
    const std::string model = m_sgp4.model().deep_space ? "SDP4 (deep space)" : "SGP4 (near Earth)";
    d.summary = "sgp4 (" + model + ", TLE " + std::to_string(set.catalog_number) + ")";
    d.scalars.push_back({"propagator", model + ", constants " + std::string(to_string(gravity)) + ", opsmode " +
                             std::string(to_string(prop.sgp4_opsmode)),
                         "",
                         "Hoots & Roehrich, Spacetrack Report #3; Vallado et al., AIAA 2006-6753"});
    d.scalars.push_back({"TLE", c.orbit.tle_source, "", ""});
    d.scalars.push_back({"catalogue number", static_cast<double>(set.catalog_number), "", ""});
    if (!set.name.empty()) d.scalars.push_back({"satellite name", set.name, "", ""});
    d.scalars.push_back({"element epoch", m_sgp4.element_epoch().to_iso8601(time_scale::utc, 6), "", "UTC"});
    d.scalars.push_back({"mean motion (Kozai)", set.mean_motion_rev_day, "rev/day", "TLE"});
    const double n_brouwer = brouwer_from_kozai_mean_motion(set.mean_motion_rev_day * 2.0 * pi / 86400.0, set.eccentricity,
                                                            set.inclination_deg * deg, sgp4_mean_motion_gravity(gravity));
    d.scalars.push_back({"mean motion (Brouwer)", n_brouwer * 86400.0 / (2.0 * pi), "rev/day", "Spacetrack Report #3 sec. 6"});
    d.scalars.push_back({"B*", set.bstar, "1/Earth radii", "TLE", "bstar"});
    d.notes.push_back("SGP4 states are TEME, converted to GCRF through PEF and ITRF (GMST 1982, polar motion; "
                      "AIAA 2006-6753 appendix C) with the case's Earth orientation parameters.");
  }
  bool analytic() const override { return true; }
  std::optional<cartesian_state> state_at(double t, std::string* why) const override {
    const epoch at = m_start + t;
    const sgp4_frame_state s = m_sgp4.state_at(at, frame_id::gcrf, m_eop.at_or_zero(at));
    if (s.status == sgp4_status::ok) return s.state;
    if (why != nullptr) {
      *why = "SGP4 stopped at " + at.to_iso8601(time_scale::utc, 3) + " (t = " + std::to_string(t) +
             " s): " + std::string(to_string(s.status)) + " (error code " + std::to_string(static_cast<int>(s.status)) + ")";
    }
    return std::nullopt;
  }
  propagated_samples propagate(const std::vector<double>& times) const override { return evaluate_each(*this, times); }

 private:
  epoch m_start;
  const eop_table& m_eop;
  sgp4_propagator m_sgp4;
};

/// Reports a space weather (CSSI or JB2008) that does not cover the propagation before integrating.
void check_space_weather_coverage(const case_settings& c) {
  const environment_settings& env = c.environment;
  if (!c.forces.drag.enabled) return;
  const epoch end = c.start + c.propagation.duration;
  if (atmosphere_uses_space_weather(env.atmosphere.model)) {
    try {
      check_space_weather_covers(*make_space_weather(env.space_weather), c.start, end);
    } catch (const invalid_input& e) {
      throw invalid_input(env.where.describe() + ": environment.space_weather: " + e.what() +
                          ": expected space weather covering the propagation (" + c.start.to_iso8601(time_scale::utc, 0) +
                          " to " + end.to_iso8601(time_scale::utc, 0) +
                          " and 3 days before), fallback_to_predictions: true, or constant or monthly indices");
    }
  }
  if (env.atmosphere.model == atmosphere_kind::jb2008) {
    // JB2008's own indices: SOLFSMY.TXT up to 5 days back (Y10), DTCFILE.TXT hourly.
    try {
      check_jb2008_covers(make_jb2008_atmosphere(env.space_weather), c.start, end);
    } catch (const invalid_input& e) {
      throw invalid_input(env.where.describe() + ": environment.space_weather: " + e.what() +
                          ": expected readable SOLFSMY.TXT and DTCFILE.TXT covering the propagation (" +
                          c.start.to_iso8601(time_scale::utc, 0) + " to " + end.to_iso8601(time_scale::utc, 0) +
                          " and 5 days before), other files ({jb2008: {solfsmy: <path>, dtcfile: <path>}}) or "
                          "constant indices ({jb2008: {constant: {...}}})");
    }
  }
}

class numerical_case_propagator final : public case_propagator {
 public:
  numerical_case_propagator(const case_settings& c, const eop_table& eop, const std::vector<event_settings>& further_events)
      : m_start(c.start), m_mass(c.spacecraft.mass) {
    check_space_weather_coverage(c);
    m_initial = initial_state_gcrf(c.orbit, c.start);
    numerical_setup setup = make_numerical_setup(c.forces, c.spacecraft, c.environment, c.propagation, eop, c.start,
                                                 std::make_pair(c.start, c.start + c.propagation.duration));
    const numerical_propagator_settings& ns = setup.integrator;
    m_propagator = std::move(setup.propagator);
    m_events = std::move(setup.events);
    // The events the analyses add (e.g. the lifetime's re-entry stop), after the case's own.
    for (orbit_event& e : make_orbit_events(further_events, c.start, eop, c.forces.ephemeris, c.forces.srp.earth_radius)) {
      m_events.push_back(std::move(e));
    }
    const std::string form = ns.form == equations_form::cowell  ? "Cowell"
                             : ns.form == equations_form::encke ? "Encke"
                                                                : "modified equinoctial elements";
    m_description.title = "numerical";
    m_description.summary = "numerical (CVODE Adams, " + form + ")";
    m_description.scalars.push_back({"propagator", "numerical, CVODE Adams, " + form, "",
                                     "SUNDIALS CVODE 6.4; Walker et al. 1985 for the equinoctial form"});
    m_description.scalars.push_back({"position tolerance", ns.position_tolerance, "m", ""});
    for (const std::string& line : setup.force_model) m_description.notes.push_back("Force model: " + line + ".");
  }
  bool analytic() const override { return false; }
  std::optional<cartesian_state> state_at(double, std::string* why) const override {
    if (why != nullptr) *why = "the numerical propagator evaluates only the times it integrated";
    return std::nullopt;
  }
  propagated_samples propagate(const std::vector<double>& times) const override {
    const numerical_propagation_result r = m_propagator->propagate(m_start, m_initial, m_mass, times, m_events);
    propagated_samples out;
    out.times = r.times;
    out.states_gcrf = r.states_gcrf;
    out.events = r.events;
    out.stopped_by_event = r.stopped_by_event;
    out.statistics = r.statistics;
    out.final_mass = r.final_mass;
    out.final_time = r.final_time;
    out.final_state_gcrf = r.final_state_gcrf;
    if (out.times.size() < times.size()) {
      out.end_note = "the propagation stopped at " + (m_start + r.final_time).to_iso8601(time_scale::utc, 3) +
                     (r.stopped_by_event ? " (a stopping event)" : "");
    }
    return out;
  }

 private:
  epoch m_start;
  double m_mass;
  // propagate() is logically const: the integrator's work space changes, not the propagator.
  std::unique_ptr<numerical_propagator<force_model_set>> m_propagator;
  std::vector<orbit_event> m_events;  ///< the case's propagation.events
};

}  // namespace

eop_table case_eop(const propagation_settings& p) {
  try {
    return p.eop.load();
  } catch (const invalid_input& e) {
    throw invalid_input(p.where.describe() + ": propagation.eop: value '" + p.eop.text() + "': " + e.what());
  }
}

std::unique_ptr<case_propagator> make_case_propagator(const case_settings& settings, const eop_table& eop,
                                                      const std::vector<event_settings>& further_events) {
  switch (settings.propagation.propagator) {
    case propagator_kind::kepler: return std::make_unique<kepler_case_propagator>(settings);
    case propagator_kind::j2_secular: return std::make_unique<j2_secular_case_propagator>(settings);
    case propagator_kind::sgp4: return std::make_unique<sgp4_case_propagator>(settings, eop);
    case propagator_kind::numerical: return std::make_unique<numerical_case_propagator>(settings, eop, further_events);
  }
  throw invalid_input(settings.propagation.where.describe() + ": propagation.propagator: value " +
                      std::to_string(static_cast<int>(settings.propagation.propagator)) + " is not a propagator: expected " +
                      propagator_kind_names.one_of());
}

}  // namespace satforge
