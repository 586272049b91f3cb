/// @file design_analysis.cpp  The orbit-design analyses (design_analysis.hpp).
#include "satforge/analyses/design_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "case_rules.hpp"
#include "settings_checks.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/design/beta_angle.hpp"
#include "satforge/design/frozen_orbit.hpp"
#include "satforge/design/repeat_ground_track.hpp"
#include "satforge/design/sun_synchronous.hpp"
#include "satforge/design/walker_constellation.hpp"
#include "satforge/meanelements/brouwer_secular.hpp"

namespace satforge {
namespace {

namespace rules = case_rules;

constexpr double km = 1e3;
const brouwer_lyddane_model earth{};  // EGM96 GM, R, J2 (the defaults)
const char* const theory = "mean elements, secular J2 (first order; node rate with the J2^2 term; EGM96 GM, R, J2)";

/// Where the design checks report: the key prefix ("design sso" on the CLI,
/// "analyses[0].design_sso" in a case) and, in a case, the reader's locations and the analysis's
/// position (messages then start with the position).
struct design_key {
  std::string key;
  const input_locations* locations = nullptr;
  input_location where;

  /// "x.yaml:12:5: " in a case, "" on the CLI.
  std::string prefix() const { return locations ? where.describe() + ": " : std::string(); }
  /// Whether the case file gave `name`.
  bool given(const std::string& name) const { return locations && locations->has(key + "." + name); }
  /// Whether the case file gave `name` as the number `x` (the settings still hold it).
  bool read(const std::string& name, double x) const { return locations && site().number(key + "." + name, x); }
  settings_checks::report_site site() const { return {*locations, where}; }
};

[[noreturn]] void fail(const design_key& key, const std::string& name, const std::string& value,
                       const std::string& expected) {
  throw invalid_input(key.prefix() + key.key + "." + name + ": value '" + value + "' is invalid: expected " + expected);
}

bool given(double x) { return !std::isnan(x); }

/// A value the case file gave is reported at its position as written (as the reader would).
void check_range(const design_key& key, const std::string& name, double x, const rules::value_range& range) {
  if (key.read(name, x)) settings_checks::check(key.site(), key.key + "." + name, x, range);
  if (!range.contains(x)) fail(key, name, rules::shown(x, range), std::string(range.expected));
}

/// An integer of the case file in [lower, upper], reported at its position.
void check_given_integer(const design_key& key, const std::string& name, int x, int lower, int upper) {
  if (key.read(name, x)) {
    settings_checks::check_integer(key.site(), key.key + "." + name, x, lower, upper,
                                   "an integer in [" + std::to_string(lower) + ", " + std::to_string(upper) + "]");
  }
}

double nodal_period(const brouwer_mean_elements& m) {
  const j2_secular_rates r = brouwer_secular_rates(m, earth);
  return two_pi / (r.mean_anomaly + r.argument_of_periapsis);
}

std::string hours_text(double h) {
  const int minutes = static_cast<int>(std::lround(h * 60.0)) % (24 * 60);
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02d:%02d", minutes / 60, minutes % 60);
  return buf;
}

void check_design(const design_sso_settings& s, const design_key& key) {
  if (given(s.altitude) == given(s.inclination))
    fail(key, given(s.altitude) ? "inclination" : "altitude", given(s.altitude) ? rules::shown(s.inclination, rules::inclination) : "(none)",
         "exactly one of altitude (-> inclination) and inclination (-> altitude)");
  if (given(s.altitude)) check_range(key, "altitude", s.altitude, rules::altitude);
  if (given(s.inclination)) check_range(key, "inclination", s.inclination, rules::design_sso_inclination);
  check_range(key, "eccentricity", s.eccentricity, rules::design_eccentricity);
  if (given(s.ltan_hours)) check_range(key, "ltan", s.ltan_hours, rules::local_time);
  check_range(key, "beta_days", s.beta_days, rules::beta_days);
}

void check_design(const design_rgt_settings& s, const design_key& key) {
  check_given_integer(key, "revolutions", s.revolutions, 1, 10000);
  check_given_integer(key, "days", s.days, 1, 100);
  if ((s.revolutions > 0) != (s.days > 0))
    fail(key, s.revolutions > 0 ? "days" : "revolutions", "(none)",
         "both revolutions and days (one solution) or neither (search min_altitude..max_altitude)");
  if (s.revolutions < 0) fail(key, "revolutions", std::to_string(s.revolutions), "an integer > 0");
  if (s.days < 0) fail(key, "days", std::to_string(s.days), "an integer > 0");
  check_range(key, "min_altitude", s.min_altitude, rules::altitude);
  check_range(key, "max_altitude", s.max_altitude, rules::altitude);
  if (s.max_altitude < s.min_altitude && key.read("max_altitude", s.max_altitude)) {
    settings_checks::fail(key.site(), key.key + ".max_altitude", s.max_altitude, "", "is below min_altitude",
                          "a length >= min_altitude (" + rules::shown(s.min_altitude, rules::altitude) + ")");
  }
  if (s.max_altitude < s.min_altitude)
    fail(key, "max_altitude", rules::shown(s.max_altitude, rules::altitude),
         "a length >= min_altitude (" + rules::shown(s.min_altitude, rules::altitude) + ")");
  check_given_integer(key, "max_days", s.max_days, 1, 100);
  if (s.max_days < 1 || s.max_days > 100) fail(key, "max_days", std::to_string(s.max_days), "an integer in [1, 100]");
  if (!s.sun_synchronous) {
    if (!given(s.inclination)) fail(key, "inclination", "(none)", "an inclination when sun_synchronous is false");
    check_range(key, "inclination", s.inclination, rules::inclination);
  } else if (given(s.inclination)) {
    fail(key, "inclination", rules::shown(s.inclination, rules::inclination),
         "no inclination with sun_synchronous: true (it is solved), or sun_synchronous: false");
  }
  check_range(key, "eccentricity", s.eccentricity, rules::design_eccentricity);
}

void check_design(const design_frozen_settings& s, const design_key& key) {
  if (!given(s.altitude)) fail(key, "altitude", "(none)", "an altitude, e.g. 800 km");
  check_range(key, "altitude", s.altitude, rules::altitude);
  if (given(s.inclination)) check_range(key, "inclination", s.inclination, rules::inclination);
}

void check_design(const design_walker_settings& s, const design_key& key) {
  walker_pattern w;
  w.inclination = given(s.inclination) ? s.inclination : 0.0;
  try {
    parse_walker_notation(s.pattern, w);
  } catch (const invalid_input&) {
    fail(key, "pattern", s.pattern, "'i:t/p/f' or 't/p/f' with integers t, p, f and i in degrees, e.g. '56:24/3/1'");
  }
  if (s.pattern.find(':') == std::string::npos && !given(s.inclination))
    fail(key, "inclination", "(none)", "an inclination, or the pattern as 'i:t/p/f'");
  if (s.pattern.find(':') != std::string::npos && given(s.inclination))
    fail(key, "inclination", rules::shown(s.inclination, rules::inclination),
         "no inclination when the pattern gives it ('" + s.pattern + "')");
  check_range(key, "inclination", w.inclination, rules::inclination);
  if (!given(s.altitude)) fail(key, "altitude", "(none)", "an altitude, e.g. 1200 km");
  check_range(key, "altitude", s.altitude, rules::altitude);
  check_range(key, "raan0", s.raan0, rules::any_angle);
  w.semi_major_axis = constants::earth_radius + s.altitude;
  try {
    walker_constellation(w);
  } catch (const invalid_input& e) {
    throw invalid_input(key.prefix() + key.key + ".pattern: value '" + s.pattern + "' is invalid: " +
                        std::string(e.what()).substr(std::string("walker_constellation: ").size()) +
                        "; expected 'i:t/p/f' with p dividing t and 0 <= f < p, e.g. '56:24/3/1'");
  }
}

/// The key of the CLI's checks (no case file: messages start with the key).
design_key cli_key(const std::string& key) { return {key, nullptr, {}}; }

}  // namespace

void validate_design(const design_sso_settings& s, const std::string& key) { check_design(s, cli_key(key)); }
void validate_design(const design_rgt_settings& s, const std::string& key) { check_design(s, cli_key(key)); }
void validate_design(const design_frozen_settings& s, const std::string& key) { check_design(s, cli_key(key)); }
void validate_design(const design_walker_settings& s, const std::string& key) { check_design(s, cli_key(key)); }

report_section run_design_sso(const design_sso_settings& s, const epoch& at) {
  report_section out;
  out.title = "Sun-synchronous orbit";
  brouwer_mean_elements m;
  m.eccentricity = s.eccentricity;
  if (given(s.altitude)) {
    m.semi_major_axis = constants::earth_radius + s.altitude;
    m.inclination = sun_synchronous_inclination(m.semi_major_axis, s.eccentricity, earth);
  } else {
    m.inclination = s.inclination;
    m.semi_major_axis = sun_synchronous_semi_major_axis(s.inclination, s.eccentricity, earth);
  }
  const j2_secular_rates r = brouwer_secular_rates(m, earth);
  out.scalars.push_back({"altitude (a - R)", (m.semi_major_axis - constants::earth_radius) / km, "km",
                         given(s.altitude) ? "given" : "solved: dW/dt = 360 deg/sidereal year with the J2^2 node term",
                         "altitude"});
  out.scalars.push_back({"semi-major axis", m.semi_major_axis / km, "km", theory});
  out.scalars.push_back({"eccentricity", m.eccentricity, "", "given"});
  out.scalars.push_back({"inclination", m.inclination / deg, "deg",
                         given(s.inclination) ? "given" : "solved: cos i = -(dW/dt)_sso / (3/2 n J2 (R/p)^2) (Vallado 4th ed. eq. 9-41) + J2^2 node term"});
  out.scalars.push_back({"node rate", r.raan / deg * 86400.0, "deg/day", "360 deg per sidereal year (365.256363 d), inertial"});
  out.scalars.push_back({"nodal period", two_pi / (r.mean_anomaly + r.argument_of_periapsis) / 60.0, "min", "2 pi / (dM/dt + dw/dt)"});
  if (given(s.ltan_hours)) {
    m.raan = raan_from_local_time_of_ascending_node(at, s.ltan_hours);
    out.scalars.push_back({"local time of ascending node", hours_text(s.ltan_hours), "", "true solar time"});
    out.scalars.push_back({"RAAN at the epoch", m.raan / deg, "deg",
                           "Sun's right ascension (analytic Sun, GCRF) + (LTAN - 12 h) 15 deg/h"});
  }
  if (s.beta_days > 0.0) {
    const std::vector<beta_sample> beta = beta_angle_history(m, at, s.beta_days * 86400.0, 86400.0, earth);
    report_table table{"beta_angle", "Beta angle and eclipse per revolution (daily)",
                       {{"day", ""}, {"epoch", "UTC"}, {"beta", "deg"}, {"eclipse", "min"}, {"eclipse fraction", ""}}, {}};
    double bmin = 1e9, bmax = -1e9, emax = 0.0, emin = 1e9;
    for (const beta_sample& b : beta) {
      table.rows.push_back({b.t / 86400.0, (at + b.t).to_iso8601(time_scale::utc, 0), b.beta / deg, b.eclipse_duration / 60.0,
                            b.eclipse_fraction});
      bmin = std::min(bmin, b.beta);
      bmax = std::max(bmax, b.beta);
      emax = std::max(emax, b.eclipse_duration);
      emin = std::min(emin, b.eclipse_duration);
    }
    const std::string how = given(s.ltan_hours) ? "node drifting at the J2 rate, analytic Sun" : "RAAN 0 at the epoch (no ltan given)";
    out.scalars.push_back({"beta angle min", bmin / deg, "deg", how});
    out.scalars.push_back({"beta angle max", bmax / deg, "deg", how});
    out.scalars.push_back({"eclipse per revolution min", emin / 60.0, "min", "cylindrical shadow, circular orbit"});
    out.scalars.push_back({"eclipse per revolution max", emax / 60.0, "min", "cylindrical shadow, circular orbit"});
    out.tables.push_back(std::move(table));
  }
  out.notes.push_back("Elements are Brouwer-Lyddane MEAN elements; convert with meanelements/ before using them as osculating.");
  return out;
}

report_section run_design_rgt(const design_rgt_settings& s) {
  rgt_inclination inc;
  inc.sun_synchronous = s.sun_synchronous;
  inc.inclination = s.sun_synchronous ? 0.0 : s.inclination;
  std::vector<repeat_ground_track> list;
  if (s.revolutions > 0) {
    list.push_back(solve_repeat_ground_track(s.revolutions, s.days, s.eccentricity, inc, earth));
  } else {
    list = repeat_ground_tracks(s.min_altitude, s.max_altitude, s.max_days, s.eccentricity, inc, earth);
  }
  report_section out;
  out.title = "Repeat ground track";
  out.scalars.push_back({"solutions", static_cast<double>(list.size()), "", theory});
  report_table table{"repeat_ground_tracks", "Repeat ground tracks (k revolutions in m nodal days)",
                     {{"revolutions", ""}, {"days", ""}, {"altitude", "km"}, {"semi-major axis", "km"}, {"inclination", "deg"},
                      {"nodal period", "min"}, {"repeat period", "day"}, {"equator spacing", "km"}, {"shift per revolution", "km"}},
                     {}};
  for (const repeat_ground_track& r : list) {
    table.rows.push_back({static_cast<double>(r.revolutions), static_cast<double>(r.days), r.altitude / km,
                          r.semi_major_axis / km, r.inclination / deg, r.nodal_period / 60.0, r.repeat_period / 86400.0,
                          r.equator_spacing / km, r.shift_per_revolution / km});
  }
  if (list.size() == 1) {
    const repeat_ground_track& r = list.front();
    out.scalars.push_back({"altitude (a - R)", r.altitude / km, "km", "k T_nodal = m T_nodal_day", "altitude"});
    out.scalars.push_back({"inclination", r.inclination / deg, "deg", s.sun_synchronous ? "sun-synchronous" : "given"});
    out.scalars.push_back({"nodal period", r.nodal_period / 60.0, "min", "2 pi / (dM/dt + dw/dt)"});
    out.scalars.push_back({"nodal day", r.nodal_day / 3600.0, "h", "2 pi / (omega_earth - dW/dt)"});
  }
  out.tables.push_back(std::move(table));
  out.notes.push_back("Earth rotation 7.292115146706979e-5 rad/s (IERS 2010); the design's error "
                      "(J2^2 node term included) measured at 17 m of ground-track drift after a 15/1 cycle, "
                      "for mean elements referred to the Earth's pole (CIRS of the epoch; GCRF z: ~1 km/day).");
  return out;
}

report_section run_design_frozen(const design_frozen_settings& s) {
  const double a = constants::earth_radius + s.altitude;
  const double i = given(s.inclination) ? s.inclination : sun_synchronous_inclination(a, 0.0, earth);
  const frozen_orbit f = frozen_orbit_j2_j3(a, i, earth);
  report_section out;
  out.title = "Frozen orbit (J2/J3)";
  out.scalars.push_back({"semi-major axis", a / km, "km", "mean"});
  out.scalars.push_back({"inclination", i / deg, "deg", given(s.inclination) ? "given" : "sun-synchronous"});
  out.scalars.push_back({"frozen eccentricity", f.eccentricity, "",
                         "e = -J3/(2 J2) (R/p) (sin i - e^2 cos^2 i / sin i) (Cook 1966), EGM96 J2, J3"});
  out.scalars.push_back({"frozen argument of perigee", f.argument_of_periapsis / deg, "deg", "de/dt = 0: cos w = 0"});
  out.scalars.push_back({"first-order eccentricity", f.first_order_eccentricity, "", "-J3 R sin i / (2 J2 a)"});
  out.scalars.push_back({"critical inclination", critical_inclination() / deg, "deg", "acos(1/sqrt(5)): dw/dt = 0 under J2"});
  out.notes.push_back("J4 and higher zonals move the real frozen point (by ~10 % in e in LEO); propagate to refine.");
  return out;
}

report_section run_design_walker(const design_walker_settings& s) {
  walker_pattern w;
  w.inclination = given(s.inclination) ? s.inclination : 0.0;
  parse_walker_notation(s.pattern, w);
  w.semi_major_axis = constants::earth_radius + s.altitude;
  w.star = s.star;
  w.raan0 = s.raan0;
  const std::vector<walker_satellite> sats = walker_constellation(w);
  report_section out;
  out.title = "Walker " + std::string(walker_type_names.to_string(s.star)) + " constellation";
  out.scalars.push_back({"pattern", s.pattern, "", "i:t/p/f (Walker 1984)"});
  out.scalars.push_back({"satellites", static_cast<double>(w.total), "", ""});
  out.scalars.push_back({"planes", static_cast<double>(w.planes), "", ""});
  out.scalars.push_back({"phasing", static_cast<double>(w.phasing), "", "f 360/t deg between adjacent planes"});
  out.scalars.push_back({"inclination", w.inclination / deg, "deg", ""});
  out.scalars.push_back({"semi-major axis", w.semi_major_axis / km, "km", "mean, circular"});
  out.scalars.push_back({"node spacing", (s.star ? 180.0 : 360.0) / w.planes, "deg", s.star ? "star: over 180 deg" : "delta: over 360 deg"});
  out.scalars.push_back({"in-plane spacing", 360.0 / (w.total / w.planes), "deg", ""});
  out.scalars.push_back({"nodal period", nodal_period(sats.front().elements) / 60.0, "min", theory});
  report_table table{"walker_elements", "Mean elements of every satellite",
                     {{"satellite", ""}, {"plane", ""}, {"slot", ""}, {"semi-major axis", "km"}, {"eccentricity", ""},
                      {"inclination", "deg"}, {"raan", "deg"}, {"argument of latitude", "deg"}},
                     {}};
  int n = 0;
  for (const walker_satellite& x : sats) {
    table.rows.push_back({static_cast<double>(++n), static_cast<double>(x.plane), static_cast<double>(x.slot),
                          x.elements.semi_major_axis / km, x.elements.eccentricity, x.elements.inclination / deg,
                          x.elements.raan / deg, x.elements.mean_anomaly / deg});
  }
  out.tables.push_back(std::move(table));
  out.notes.push_back("Elements are circular Brouwer-Lyddane MEAN elements (e = 0, argument of latitude = M).");
  return out;
}

namespace {

/// The design checks of a case's analysis: messages start with the analysis's position, a value
/// the case file gave is reported at its own position as written.
template <class Settings>
void validate_design_at(const Settings& s, const analysis_check& c) {
  check_design(s, design_key{c.key, &c.settings.locations, c.where});
}

}  // namespace

void analysis_entry<design_sso_settings>::validate(const design_sso_settings& s, const analysis_check& c) { validate_design_at(s, c); }
void analysis_entry<design_rgt_settings>::validate(const design_rgt_settings& s, const analysis_check& c) { validate_design_at(s, c); }
void analysis_entry<design_frozen_settings>::validate(const design_frozen_settings& s, const analysis_check& c) { validate_design_at(s, c); }
void analysis_entry<design_walker_settings>::validate(const design_walker_settings& s, const analysis_check& c) {
  const design_key key{c.key, &c.settings.locations, c.where};
  if (!key.given("pattern")) return validate_design_at(s, c);
  // A pattern from a case file: the values' ranges at their positions, then the pattern as a whole
  // (whatever the constellation check finds is reported at the pattern).
  if (key.given("inclination")) check_range(key, "inclination", s.inclination, rules::inclination);
  if (key.given("altitude")) check_range(key, "altitude", s.altitude, rules::altitude);
  try {
    check_design(s, cli_key(c.key));
  } catch (const invalid_input& e) {
    settings_checks::fail(key.site(), c.key + ".pattern", s.pattern, "is not a valid pattern (" + std::string(e.what()) + ")",
                          "'i:t/p/f' with p dividing t and 0 <= f < p, e.g. '56:24/3/1'");
  }
}

report_section analysis_entry<design_sso_settings>::run(const design_sso_settings& s, analysis_context& context) {
  return run_design_sso(s, context.settings().start);
}
report_section analysis_entry<design_rgt_settings>::run(const design_rgt_settings& s, analysis_context&) { return run_design_rgt(s); }
report_section analysis_entry<design_frozen_settings>::run(const design_frozen_settings& s, analysis_context&) {
  return run_design_frozen(s);
}
report_section analysis_entry<design_walker_settings>::run(const design_walker_settings& s, analysis_context&) {
  return run_design_walker(s);
}

}  // namespace satforge
