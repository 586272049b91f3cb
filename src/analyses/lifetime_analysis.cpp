/// @file lifetime_analysis.cpp  The `lifetime` analysis (lifetime_analysis.hpp).
#include "satforge/analyses/lifetime_analysis.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "satforge/analyses/case_trajectory.hpp"
#include "satforge/analyses/initial_state.hpp"
#include "settings_checks.hpp"
#include "satforge/atmosphere/atmosphere_factory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/forces/force_factory.hpp"
#include "satforge/frames/transforms.hpp"
#include "satforge/meanelements/brouwer_lyddane.hpp"
#include "satforge/meanelements/brouwer_secular.hpp"
#include "satforge/operations/lifetime_monte_carlo.hpp"
#include "satforge/propagation/averaged_propagator.hpp"

namespace satforge {
namespace {

namespace rules = case_rules;

constexpr double km = 1e3;
constexpr double default_averaged_cap = 100.0 * constants::julian_year;
constexpr rules::value_range stop_altitude_range{0.0, true, 1000e3, true, 1e3, "km", "an altitude in (0, 1000) km, e.g. 120 km"};
constexpr rules::value_range cap_range{0.0, false, 1000.0 * constants::julian_year, false, constants::julian_year, "years",
                                       "a span in (0, 1000] years, e.g. 100 years (0 or none: the method's default)"};
constexpr rules::value_range rule_range{0.0, true, 1000.0 * constants::julian_year, false, constants::julian_year, "years",
                                        "a span > 0, e.g. 25 years or 5 years"};
constexpr rules::value_range step_range{0.0, false, 10.0 * constants::julian_year, false, constants::seconds_per_day, "days",
                                        "a step > 0, e.g. 1 day (0 or none: 1 day numerical, 10 days averaged)"};
constexpr rules::value_range nodes_range{8.0, false, 1024.0, false, 1.0, "", "an integer in [8, 1024], e.g. 32"};
constexpr rules::value_range samples_range{1.0, false, 1e6, false, 1.0, "", "an integer in [1, 1000000], e.g. 1000"};
constexpr rules::value_range relative_sigma_range{0.0, false, 1.0 / 3.0, true, 0.01, "%",
                                                  "a relative 1-sigma in [0, 33.3) %, e.g. 10 %"};
constexpr rules::value_range sigma_length_range{0.0, false, 1000e3, false, 1e3, "km", "a 1-sigma >= 0, e.g. 1 km"};
constexpr rules::value_range sigma_eccentricity_range{0.0, false, 0.5, false, 1.0, "", "a 1-sigma in [0, 0.5], e.g. 1e-4"};
constexpr rules::value_range percentile_range{0.0, false, 100.0, false, 1.0, "", "a percentile in [0, 100], e.g. 5"};
const char* const reentry_event_name = "re-entry (lifetime)";

double default_step(lifetime_method method) {
  return method == lifetime_method::averaged ? 10.0 * constants::seconds_per_day : constants::seconds_per_day;
}
double history_step(const lifetime_analysis_settings& s) { return s.step > 0.0 ? s.step : default_step(s.method); }
bool uses_numerical(lifetime_method m) { return m != lifetime_method::averaged; }
bool uses_averaged(lifetime_method m) { return m != lifetime_method::numerical; }

std::string years_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", seconds / constants::julian_year);
  return text;
}

/// The case's indices with each day's 3-hourly ap replaced by its daily Ap: a decades-long averaged
/// run steps over days, and the 3-hour structure (which averages out over the day its nodes span)
/// would force sub-day steps.
class daily_ap_space_weather final : public space_weather_provider {
 public:
  explicit daily_ap_space_weather(std::shared_ptr<const space_weather_provider> source) : m_source(std::move(source)) {}
  space_weather_day day(int mjd) const override {
    space_weather_day d = m_source->day(mjd);
    d.ap.fill(d.ap_daily);
    return d;
  }

 private:
  std::shared_ptr<const space_weather_provider> m_source;
};

/// The mean (Brouwer-Lyddane) elements of the case's initial state as averaged elements.
averaged_elements initial_mean_elements(const case_settings& c) {
  return averaged_elements::from_keplerian(mean_as_keplerian(cartesian_to_brouwer_mean(initial_state_gcrf(c.orbit, c.start))));
}

/// One lifetime: when (if) the orbit re-entered and the history rows it made.
struct lifetime_run {
  bool reentered = false;
  double lifetime = 0.0;  ///< [s] from the case epoch: the re-entry, or the last time reached
  report_table history;
};

/// Density [kg/m^3] at the perigee of mean elements at `at` (zero EOP, as the averaged run: a
/// report value, decades beyond any EOP table).
double perigee_density(const shared_atmosphere& air, const averaged_elements& x, const epoch& at, double gm) {
  const auto perigee = keplerian_elements::from_semi_major_axis(x.semi_major_axis, x.eccentricity(), x.inclination(),
                                                                x.raan(), x.argument_of_periapsis(), 0.0);
  const vec3 r = keplerian_to_cartesian(perigee, gm).r;
  return air.density(at, gcrf_to_itrf_matrix(at) * r);
}

/// The columns of a history table; with the indices when the atmosphere reads them.
std::vector<report_column> history_columns(bool with_indices) {
  std::vector<report_column> columns{{"time", "d"},
                                     {"epoch (UTC)", ""},
                                     {"mean semi-major axis", "km"},
                                     {"mean perigee altitude", "km", "mean_perigee_altitude"},
                                     {"mean apogee altitude", "km", "mean_apogee_altitude"},
                                     {"mean eccentricity", ""},
                                     {"mean inclination", "deg"},
                                     {"density at mean perigee", "kg/m^3", "perigee_density"}};
  if (with_indices) {
    columns.push_back({"F10.7", "sfu", "f107"});
    columns.push_back({"F10.7 81-day mean", "sfu", "f107_center81"});
    columns.push_back({"Ap", "", "ap"});
  }
  return columns;
}

class history_writer {
 public:
  history_writer(analysis_context& context, std::string name, std::string title)
      : m_context(context),
        m_indices(atmosphere_uses_space_weather(context.settings().environment.atmosphere.model)),
        m_air(make_atmosphere(context.settings().environment.atmosphere, context.settings().environment.space_weather)) {
    m_table.name = std::move(name);
    m_table.title = std::move(title);
    m_table.columns = history_columns(m_indices);
  }
  void add(double t, const averaged_elements& x) {
    const case_settings& c = m_context.settings();
    const epoch at = c.start + t;
    // Cell by cell: GCC 12 warns (-Wmaybe-uninitialized, a false positive) on a braced list of
    // number and text variants here.
    std::vector<report_value> row;
    row.reserve(m_table.columns.size());
    row.emplace_back(t / constants::seconds_per_day);
    row.emplace_back(at.to_iso8601(time_scale::utc, 0));
    for (const double value : {x.semi_major_axis / km, (x.perigee_radius() - constants::wgs84_a) / km,
                               (x.apogee_radius() - constants::wgs84_a) / km, x.eccentricity(), x.inclination() / deg,
                               perigee_density(m_air, x, at, c.orbit.gm)}) {
      row.emplace_back(value);
    }
    if (m_indices) {
      const space_weather_day d = m_context.space_weather().day(utc_day_mjd(at));
      row.push_back(d.f107_obs);
      row.push_back(d.f107_obs_center81);
      row.push_back(d.ap_daily);
    }
    m_table.rows.push_back(std::move(row));
  }
  report_table take() { return std::move(m_table); }

 private:
  analysis_context& m_context;
  bool m_indices;
  shared_atmosphere m_air;
  report_table m_table;
};

lifetime_run run_averaged(const lifetime_analysis_settings& s, analysis_context& context, report_section& section) {
  const case_settings& c = context.settings();
  std::shared_ptr<const space_weather_provider> indices;
  if (atmosphere_uses_space_weather(c.environment.atmosphere.model)) {
    indices = std::make_shared<const daily_ap_space_weather>(make_space_weather(c.environment.space_weather));
  }
  const built_force_model model =
      make_force_model(c.forces, c.spacecraft, c.environment.atmosphere, c.environment.space_weather, indices);
  averaged_propagator_settings settings;
  settings.quadrature_points = s.quadrature_points;
  settings.stop_perigee_altitude = s.stop_altitude;
  // Zero EOP: decades beyond any EOP table; UT1-UTC < 1 s moves a node's longitude by < 0.005 deg.
  averaged_propagator propagator(model.forces, model.central_gm, settings, make_environment(eop_table{}, c.forces.ephemeris));
  const double cap = lifetime_cap(s, c);
  const averaged_propagation_result r =
      propagator.propagate(c.start, initial_mean_elements(c), c.spacecraft.mass, output_grid(cap, history_step(s)));
  history_writer history(context, "lifetime_averaged", "Decay history (averaged)");
  for (std::size_t k = 0; k < r.times.size(); ++k) history.add(r.times[k], r.elements[k]);
  if (r.reentered) history.add(r.final_time, r.final_elements);
  section.scalars.push_back({"averaged: integrator steps", static_cast<double>(r.statistics.steps), "", "", "averaged_steps"});
  section.notes.push_back("Averaged: Brouwer-Lyddane mean elements of the initial state, Gauss's equations averaged over "
                          "the mean orbit (" + std::to_string(s.quadrature_points) +
                          " nodes, spread over a sidereal day) for the case's force model; first order, no J2^2 "
                          "secular terms; each day's Ap for its 3-hourly ap; zero EOP; re-entry when the mean perigee "
                          "is " + rules::number_text(s.stop_altitude / km) + " km above the equatorial radius "
                          "(6378.137 km).");
  for (const std::string& line : model.description) section.notes.push_back("Force model: " + line + ".");
  return {r.reentered, r.final_time, history.take()};
}

lifetime_run run_numerical(const lifetime_analysis_settings& s, analysis_context& context, report_section& section) {
  const case_settings& c = context.settings();
  const case_trajectory& path = context.trajectory();
  std::string end_note;
  const trajectory orbit = path.sample(output_grid(lifetime_cap(s, c), history_step(s)), &end_note);
  history_writer history(context, "lifetime_numerical", "Decay history (numerical)");
  bool mean_failed = false;
  const auto add = [&](double t, const cartesian_state& state) {
    averaged_elements x;
    try {
      x = averaged_elements::from_keplerian(mean_as_keplerian(cartesian_to_brouwer_mean(state)));
    } catch (const std::exception&) {  // near the critical inclination: the osculating elements
      x = averaged_elements::from_keplerian(cartesian_to_keplerian(state, c.orbit.gm));
      mean_failed = true;
    }
    history.add(t, x);
  };
  for (std::size_t k = 0; k < orbit.times.size(); ++k) add(orbit.times[k], orbit.states_gcrf[k]);
  const propagated_samples& run = path.integrated();
  bool reentered = false;
  for (const orbit_event_occurrence& e : run.events) reentered = reentered || e.name == reentry_event_name;
  reentered = reentered && run.stopped_by_event;
  if (reentered) add(run.final_time, run.final_state_gcrf);
  section.notes.push_back("Numerical: " + path.used_note() + " Stopped when the geodetic altitude falls to " +
                          rules::number_text(s.stop_altitude / km) + " km; the history gives the Brouwer-Lyddane mean "
                          "elements of each state" +
                          std::string(mean_failed ? " (osculating where the mean ones are undefined)" : "") + ".");
  if (!end_note.empty() && !reentered) section.notes.push_back("Numerical: " + end_note + ".");
  return {reentered, run.final_time, history.take()};
}

/// The Monte Carlo of the averaged lifetime: the distribution's scalars and its samples' table.
void run_monte_carlo(const lifetime_analysis_settings& s, analysis_context& context, report_section& section) {
  const case_settings& c = context.settings();
  const lifetime_monte_carlo_options& o = s.monte_carlo;
  lifetime_case nominal;
  nominal.forces = c.forces;
  nominal.spacecraft = c.spacecraft;
  nominal.atmosphere = c.environment.atmosphere;
  nominal.space_weather = c.environment.space_weather;
  if (c.environment.space_weather.kind == space_weather_settings::source::scenario) {
    const std::string& file = c.environment.space_weather.file;
    nominal.scenario_table = std::make_shared<const space_weather_table>(
        is_shipped_file(file) ? space_weather_table::load_default() : space_weather_table::load(file));
    nominal.scenario = c.environment.space_weather.scenario;
  }
  nominal.start = c.start;
  nominal.mean = initial_mean_elements(c);
  // nominal.eop stays empty: zero EOP, as the averaged run (decades past any EOP table)
  const lifetime_dispersions& d = o.dispersions;
  lifetime_monte_carlo_settings settings;
  settings.samples = o.samples;
  settings.seed = o.seed;
  settings.cap = lifetime_cap(s, c);
  settings.propagator.quadrature_points = s.quadrature_points;
  settings.propagator.stop_perigee_altitude = s.stop_altitude;
  const lifetime_distribution r = run_lifetime_monte_carlo(nominal, d, settings);
  int complying = 0;
  for (const lifetime_sample& x : r.samples) complying += x.reentered && x.lifetime <= s.rule ? 1 : 0;
  const double years = constants::julian_year;
  section.scalars.push_back({"Monte Carlo: samples", static_cast<double>(o.samples), "", "", "monte_carlo_samples"});
  section.scalars.push_back({"Monte Carlo: re-entered within the cap", static_cast<double>(r.reentered), "", "",
                             "monte_carlo_reentered"});
  section.scalars.push_back({"Monte Carlo: median lifetime", r.median / years, "yr", "", "monte_carlo_median"});
  section.scalars.push_back({"Monte Carlo: 5 % lifetime", r.p5 / years, "yr", "", "monte_carlo_p5"});
  section.scalars.push_back({"Monte Carlo: 95 % lifetime", r.p95 / years, "yr",
                             r.p95 >= settings.cap ? "at least the cap: some samples did not re-enter" : "",
                             "monte_carlo_p95"});
  section.scalars.push_back({"Monte Carlo: complying", 100.0 * complying / o.samples, "%",
                             "samples re-entering within the rule", "monte_carlo_complying"});
  report_table t;
  t.name = "lifetime_monte_carlo";
  t.title = "Monte Carlo samples (averaged)";
  t.columns = {{"sample", ""}, {"drag coefficient", ""}, {"drag area", "m^2"}, {"mass", "kg"},
               {"mean semi-major axis", "km"}, {"mean eccentricity", ""}, {"solar-activity percentile", "%", "percentile"},
               {"re-entered", ""}, {"lifetime", "yr"}};
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const lifetime_sample& x = r.samples[k];
    std::vector<report_value> row;
    for (const double v : {static_cast<double>(k), x.drag_coefficient, x.drag_area, x.mass, x.semi_major_axis / km,
                           x.eccentricity, x.percentile}) {
      row.emplace_back(v);
    }
    row.emplace_back(std::string(x.reentered ? "yes" : "no"));
    row.emplace_back(x.lifetime / years);
    t.rows.push_back(std::move(row));
  }
  section.tables.push_back(std::move(t));
  section.notes.push_back("Monte Carlo: " + std::to_string(o.samples) + " averaged runs, seed " + std::to_string(o.seed) +
                          "; 1-sigma Cd " + rules::number_text(100.0 * d.drag_coefficient) + " %, area " +
                          rules::number_text(100.0 * d.drag_area) + " %, mass " + rules::number_text(100.0 * d.mass) +
                          " %, a " + rules::number_text(d.semi_major_axis / km) + " km, e " +
                          rules::number_text(d.eccentricity) + " (Gaussian, truncated at 3 sigma); solar-activity "
                          "percentile uniform in [" + rules::number_text(d.percentile_low) + ", " +
                          rules::number_text(d.percentile_high) + "]. A sample without re-entry counts as the cap.");
}

/// The outcome of one lifetime: re-entry epoch and lifetime, the verdict and its margin; `label`
/// and `id` prefix the scalars when both methods run ("averaged: ", "averaged_").
void add_outcome(const lifetime_analysis_settings& s, const lifetime_run& r, const epoch& start, double cap,
                 const std::string& label, const std::string& id, report_section& section) {
  if (r.reentered) {
    section.scalars.push_back({label + "re-entry epoch", (start + r.lifetime).to_iso8601(time_scale::utc, 0), "", "",
                               id + "reentry_epoch"});
    section.scalars.push_back({label + "lifetime", r.lifetime / constants::julian_year, "yr", "", id + "lifetime"});
  } else {
    section.scalars.push_back({label + "lifetime", "more than " + years_text(cap) + " years (no re-entry within the cap)",
                               "", "", id + "lifetime"});
  }
  const bool complies = r.reentered && r.lifetime <= s.rule;
  const std::string rule = years_text(s.rule) + "-year rule";
  section.scalars.push_back({label + "compliance", complies ? "complies with the " + rule : "does not comply with the " + rule,
                             "", "", id + "compliance"});
  if (r.reentered) {
    section.scalars.push_back({label + "margin", (s.rule - r.lifetime) / constants::julian_year, "yr",
                               "rule minus lifetime (negative: late)", id + "margin"});
  }
}

}  // namespace

double lifetime_cap(const lifetime_analysis_settings& s, const case_settings& c) {
  if (s.max_duration > 0.0) return s.max_duration;
  return uses_numerical(s.method) ? c.propagation.duration : default_averaged_cap;
}

void analysis_entry<lifetime_analysis_settings>::validate(const lifetime_analysis_settings& s, const analysis_check& check) {
  using settings_checks::fail;
  const case_settings& c = check.settings;
  settings_checks::check(check.where, check.key + ".stop_altitude", s.stop_altitude, stop_altitude_range);
  settings_checks::check(check.where, check.key + ".max_duration", s.max_duration, cap_range);
  settings_checks::check(check.where, check.key + ".rule", s.rule, rule_range);
  settings_checks::check(check.where, check.key + ".step", s.step, step_range);
  settings_checks::check(check.where, check.key + ".quadrature_points", s.quadrature_points, nodes_range);
  if (uses_numerical(s.method)) {
    if (c.propagation.propagator != propagator_kind::numerical) {
      fail(check.where, check.key + ".method", std::string(lifetime_method_names.to_string(s.method)),
           "needs the numerical propagator (propagation.propagator is " +
               std::string(propagator_kind_names.to_string(c.propagation.propagator)) + ")",
           "averaged, or propagation.propagator: numerical");
    }
    if (s.max_duration > c.propagation.duration) {
      fail(check.where, check.key + ".max_duration", years_text(s.max_duration) + " years",
           "is longer than propagation.duration (" + years_text(c.propagation.duration) + " years)",
           "at most the propagation's duration (or give none)");
    }
  }
  if (!c.forces.drag.enabled) {
    fail(c.forces.gravity.where.line > 0 ? c.forces.gravity.where : check.where, "forces.drag", "false",
         "leaves the orbit without decay", "forces.drag: true for a lifetime analysis");
  }
  const lifetime_monte_carlo_options& mc = s.monte_carlo;
  if (mc.samples > 0) {
    const std::string k = check.key + ".monte_carlo";
    if (!uses_averaged(s.method)) {
      fail(check.where, k, "(given)", "needs the averaged method", "method: averaged or both with a Monte Carlo");
    }
    settings_checks::check(check.where, k + ".samples", mc.samples, samples_range);
    settings_checks::check(check.where, k + ".drag_coefficient", mc.dispersions.drag_coefficient, relative_sigma_range);
    settings_checks::check(check.where, k + ".drag_area", mc.dispersions.drag_area, relative_sigma_range);
    settings_checks::check(check.where, k + ".mass", mc.dispersions.mass, relative_sigma_range);
    settings_checks::check(check.where, k + ".semi_major_axis", mc.dispersions.semi_major_axis, sigma_length_range);
    settings_checks::check(check.where, k + ".eccentricity", mc.dispersions.eccentricity, sigma_eccentricity_range);
    settings_checks::check(check.where, k + ".percentile[0]", mc.dispersions.percentile_low, percentile_range);
    settings_checks::check(check.where, k + ".percentile[1]", mc.dispersions.percentile_high, percentile_range);
    if (mc.dispersions.percentile_low > mc.dispersions.percentile_high) {
      fail(check.where, k + ".percentile", "[" + rules::number_text(mc.dispersions.percentile_low) + ", " +
           rules::number_text(mc.dispersions.percentile_high) + "]", "is not ordered", "[low, high] with low <= high, e.g. [5, 95]");
    }
    const bool scenario = c.environment.space_weather.kind == space_weather_settings::source::scenario;
    if (!scenario && mc.dispersions.percentile_low != mc.dispersions.percentile_high) {
      fail(check.where, k + ".percentile", "[" + rules::number_text(mc.dispersions.percentile_low) + ", " +
           rules::number_text(mc.dispersions.percentile_high) + "]", "needs a solar-activity scenario",
           "environment.space_weather: {scenario: ...} to disperse the solar activity");
    }
  }
  const averaged_elements mean = initial_mean_elements(c);
  if (!(mean.perigee_radius() - constants::wgs84_a > s.stop_altitude)) {
    fail(check.where, check.key + ".stop_altitude", rules::number_text(s.stop_altitude / km) + " km",
         "is not below the initial mean perigee altitude (" +
             rules::number_text(std::round((mean.perigee_radius() - constants::wgs84_a) / 1.0) / km) + " km)",
         "a re-entry altitude below the orbit's perigee, e.g. 120 km");
  }
}

void analysis_entry<lifetime_analysis_settings>::request(const lifetime_analysis_settings& s, const case_settings& c,
                                                         std::vector<double>& times) {
  if (!uses_numerical(s.method)) return;
  const std::vector<double> grid = output_grid(lifetime_cap(s, c), history_step(s));
  times.insert(times.end(), grid.begin(), grid.end());
}

void analysis_entry<lifetime_analysis_settings>::events(const lifetime_analysis_settings& s, const case_settings&,
                                                        std::vector<event_settings>& events) {
  if (!uses_numerical(s.method)) return;
  event_settings reentry = event_settings::altitude_crossing(s.stop_altitude, event_direction::decreasing, true);
  reentry.name = reentry_event_name;
  events.push_back(reentry);
}

report_section analysis_entry<lifetime_analysis_settings>::run(const lifetime_analysis_settings& s, analysis_context& context) {
  const case_settings& c = context.settings();
  report_section section;
  section.title = "Orbital lifetime";
  const double cap = lifetime_cap(s, c);
  section.scalars.push_back({"method", std::string(lifetime_method_names.to_string(s.method)), "", ""});
  section.scalars.push_back({"re-entry altitude", s.stop_altitude / km, "km",
                             uses_averaged(s.method) ? "mean perigee (averaged), geodetic (numerical)" : "geodetic"});
  section.scalars.push_back({"cap", cap / constants::julian_year, "yr", "the longest span propagated"});
  section.scalars.push_back({"rule", s.rule / constants::julian_year, "yr", "re-entry within this span of the case epoch"});
  std::optional<lifetime_run> averaged, numerical;
  if (uses_averaged(s.method)) averaged = run_averaged(s, context, section);
  if (uses_numerical(s.method)) numerical = run_numerical(s, context, section);
  const bool both = s.method == lifetime_method::both;
  if (averaged) add_outcome(s, *averaged, c.start, cap, both ? "averaged: " : "", both ? "averaged_" : "", section);
  if (numerical) add_outcome(s, *numerical, c.start, cap, both ? "numerical: " : "", both ? "numerical_" : "", section);
  if (s.monte_carlo.samples > 0) run_monte_carlo(s, context, section);
  if (averaged && numerical && averaged->reentered && numerical->reentered) {
    section.scalars.push_back({"averaged minus numerical", 100.0 * (averaged->lifetime / numerical->lifetime - 1.0), "%",
                               "of the numerical lifetime", "averaged_minus_numerical"});
  }
  if (atmosphere_uses_space_weather(c.environment.atmosphere.model)) {
    section.notes.push_back("Space weather: " + describe_space_weather(c.environment.space_weather) + ".");
  }
  if (averaged) section.tables.push_back(std::move(averaged->history));
  if (numerical) section.tables.push_back(std::move(numerical->history));
  return section;
}

}  // namespace satforge
