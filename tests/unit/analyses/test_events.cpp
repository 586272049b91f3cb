// Events of a numerical propagation in a case: the `events` table, a stop by an event as the
// outcome, nodes and apsides against Kepler's laws, an impulsive manoeuvre against vis-viva,
// and a user gravity file against the shipped model.
#include <catch2/catch.hpp>

#include "report_lookup.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "satforge/analyses/run_case.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/io/case_loader.hpp"

using namespace satforge;
using namespace satforge::test;
using Catch::Matchers::Contains;

namespace {

const std::string cases = std::string(SATFORGE_TEST_DATA_DIR) + "/cases/";

/// The times [s] of the rows of the events table named `event`.
std::vector<double> times_of(const report_table& events, const std::string& event) {
  std::vector<double> t;
  for (const auto& row : events.rows)
    if (std::get<std::string>(row[2]) == event) t.push_back(std::get<double>(row[0]));
  return t;
}

/// Kepler's third law at 200 km: T = 2 pi sqrt(a^3 / GM) = 88.49 min [s].
double period_at_200km() {
  return two_pi * std::sqrt(std::pow(constants::earth_radius + 200e3, 3) / constants::earth_gm);
}

}  // namespace

TEST_CASE("events: a descent through 150 km stops the propagation there", "[analyses][events]") {
  const case_settings c = load_case_file(cases + "decay_stop.yaml");
  REQUIRE(c.propagation.events.size() == 2);
  const report rep = run_case(c);
  const report_section& s = rep.sections.front();
  CHECK(std::get<std::string>(scalar(s, "stopped by event")) == "re-entry");
  const double t_stop = number(s, "stop time");
  // Decay from 200 km: da/dt = -rho (Cd A / m) sqrt(GM a) (King-Hele, circular orbit) is 3 m/s
  // at 200 km (Vallado Table 8-4: 2.789e-10 kg/m^3; Cd A / m = 0.22 m^2/kg), faster below (a
  // 30-km scale height): 50 km take more than an orbit and well under a day.
  CHECK(t_stop > period_at_200km());
  CHECK(t_stop < 86400.0);
  CHECK(std::get<std::string>(scalar(s, "stop epoch")) == (c.start + t_stop).to_iso8601(time_scale::utc, 3));

  const report_table& events = table(s, "events");
  REQUIRE(!events.rows.empty());
  const std::size_t last = events.rows.size() - 1;
  CHECK(std::get<std::string>(events.rows[last][2]) == "re-entry");
  CHECK(std::get<std::string>(events.rows[last][3]) == "decreasing");
  CHECK(cell(events, last, "time") == t_stop);
  // At the root of g = h - 150 km: CVODE locates it to 100 u (|t| + |h|) in time (u = 2.2e-16,
  // so < 1e-9 s here), i.e. far below 1 mm at a descent rate of ~100 m/s; the table's height is
  // computed with the exact ERFA rotation, the event's with the interpolated one (< 0.35 mm,
  // frames/earth_orientation_cache.hpp).
  CHECK(std::abs(cell(events, last, "altitude") - 150.0) < 1e-6);
  // One ascending node came before, about one period after the start on the equator (argument
  // of latitude 0, a root at the start itself is not reported): Kepler's third law at 200 km,
  // T = 2 pi sqrt(a^3 / GM) = 88.49 min, within 1 % (J2 and the decay shorten it).
  const std::vector<double> nodes = times_of(events, "ascending node");
  REQUIRE(nodes.size() == 1);
  CHECK(nodes[0] == Approx(period_at_200km()).epsilon(0.01));

  // The trajectory ends at the stop: the last rows are at t_stop, at 150 km.
  const report_table& geo = table(s, "geodetic");
  CHECK(cell(geo, geo.rows.size() - 1, "time") == t_stop);
  CHECK(std::abs(cell(geo, geo.rows.size() - 1, "height") - 150.0) < 1e-6);
  CHECK(cell(geo, geo.rows.size() - 2, "time") < t_stop);
  const report_table& gcrf = table(s, "state_gcrf");
  CHECK(gcrf.rows.size() == geo.rows.size());
  CHECK(number(s, "output rows") == static_cast<double>(geo.rows.size()));
  // The grid rows before the stop are every 60 s, then the stop itself.
  CHECK(geo.rows.size() == static_cast<std::size_t>(std::floor(t_stop / 60.0)) + 2);
}

TEST_CASE("events: nodes and apsides over a day, two-body, against Kepler's laws", "[analyses][events]") {
  case_settings c;
  c.name = "nodes and apsides";
  c.start = epoch::parse("2005-01-01T00:00:00Z");
  c.orbit.kind = orbit_settings::form::keplerian;
  const double a = 7000e3, e = 0.01, omega = 30.0 * deg, nu0 = 45.0 * deg;
  c.orbit.semi_major_axis = a;
  c.orbit.eccentricity = e;
  c.orbit.inclination = 51.6 * deg;
  c.orbit.argument_of_periapsis = omega;
  c.orbit.anomaly = nu0;
  c.propagation.propagator = propagator_kind::numerical;
  c.propagation.duration = 86400.0;
  c.propagation.step = 3600.0;
  c.propagation.eop = eop_settings::parse("none");
  c.forces.gravity = {gravity_model_kind::point_mass, 0, 0};
  for (event_kind k : {event_kind::ascending_node, event_kind::descending_node, event_kind::periapsis,
                       event_kind::apoapsis}) {
    c.propagation.events.push_back(event_settings::crossing(k));
  }
  analysis_settings propagate;
  propagate.parameters = propagate_analysis_settings{{frame_id::gcrf}, false, false};
  c.analyses.push_back(propagate);
  const report_section s = run_case(c).sections.front();
  CHECK(std::get<std::string>(scalar(s, "stopped by event")) == "no");
  const report_table& events = table(s, "events");

  // Two-body: n = sqrt(GM / a^3), period P = 2 pi / n (Kepler's third law); the time from the
  // start to true anomaly nu is (M(nu) - M(nu0)) / n mod P with M = E - e sin E and
  // tan(E / 2) = sqrt((1 - e) / (1 + e)) tan(nu / 2) (Vallado 4th ed. eqs. 2-4, 2-9). The
  // equator (a node) is crossed at argument of latitude omega + nu = 0 (ascending) or pi.
  const double n = std::sqrt(constants::earth_gm / (a * a * a));
  const double period = two_pi / n;
  auto mean_anomaly = [e](double nu) {
    const double big_e = 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(nu / 2.0), std::sqrt(1.0 + e) * std::cos(nu / 2.0));
    return big_e - e * std::sin(big_e);
  };
  struct expected {
    std::string name;
    double nu;  // true anomaly of the event [rad]
  };
  for (const expected& x : {expected{"ascending node", -omega}, expected{"descending node", pi - omega},
                            expected{"periapsis", 0.0}, expected{"apoapsis", pi}}) {
    double first = std::fmod(mean_anomaly(x.nu) - mean_anomaly(nu0), two_pi) / n;
    if (first <= 0.0) first += period;
    const auto count = static_cast<std::size_t>(std::floor((c.propagation.duration - first) / period)) + 1;
    const std::vector<double> t = times_of(events, x.name);
    INFO(x.name << ": first at " << first << " s, period " << period << " s");
    REQUIRE(t.size() == count);  // 15 or 16 in a day for a 97.1 min period
    for (std::size_t k = 0; k < t.size(); ++k) {
      // root location to CVODE's tolerance; the state to the 1e-5 m position tolerance
      CHECK(std::abs(t[k] - (first + static_cast<double>(k) * period)) < 1e-3);
    }
  }
}

TEST_CASE("events: an impulsive manoeuvre changes the semi-major axis as vis-viva says", "[analyses][events]") {
  const case_settings c = load_case_file(cases + "manoeuvre.yaml");
  REQUIRE(c.propagation.events.size() == 1);
  const report_section s = run_case(c).sections.front();
  const report_table& events = table(s, "events");
  REQUIRE(events.rows.size() == 1);
  CHECK(std::get<std::string>(events.rows[0][2]) == "raise");
  CHECK(cell(events, 0, "time") == 3600.0);
  CHECK(cell(events, 0, "mass") == 100.0);  // before the burn

  // Circular, r = 7000 km, v = sqrt(GM / r); an along-track dv = 10 m/s (rsw S = v^ on a
  // circular orbit) gives, by vis-viva v^2 = GM (2 / r - 1 / a), a1 = 1 / (2 / r - (v + dv)^2 / GM).
  // Gauss's equation da/dt = 2 a^2 v / GM * a_T (Vallado 4th ed. eq. 9-24, tangential
  // acceleration) integrated over an impulse gives da = 2 a^2 v dv / GM = 2 r x with x = dv / v
  // on a circular orbit; vis-viva expands to r (1 + 2x + 5x^2 + 12x^3 + ...).
  const double gm = constants::earth_gm, r = 7000e3, dv = 10.0;
  const double v = std::sqrt(gm / r), x = dv / v;
  const double a1 = 1.0 / (2.0 / r - (v + dv) * (v + dv) / gm);
  const double gauss = 2.0 * r * r * v * dv / gm;
  const report_table& el = table(s, "elements");
  for (std::size_t k = 0; k < el.rows.size(); ++k) {
    const double t = cell(el, k, "time");
    const double a_km = cell(el, k, "semi-major axis");
    INFO("t = " << t << " s");
    // before: the initial circle; after: the new ellipse, constant (two-body), to < 1 m
    if (t < 3600.0) CHECK(std::abs(a_km * 1e3 - r) < 1e-3);
    if (t > 3600.0) {
      CHECK(std::abs(a_km * 1e3 - a1) < 1.0);
      CHECK(std::abs(a_km * 1e3 - r - gauss - 5.0 * r * x * x) < 1.0);  // 12 r x^3 = 0.15 m
    }
  }
  CHECK(a1 - r == Approx(18.61e3).epsilon(1e-3));  // 2 r x = 18.55 km, + 5 r x^2 = 61 m
  // Rocket equation m1 = m0 exp(-dv / (g0 Isp)), g0 = 9.80665 m/s^2, Isp = 220 s.
  CHECK(number(s, "final mass") == Approx(100.0 * std::exp(-dv / (9.80665 * 220.0))).epsilon(1e-12));
  CHECK(std::get<std::string>(scalar(s, "stopped by event")) == "no");
}

TEST_CASE("events: a manoeuvre with stop ends the propagation just after the burn", "[analyses][events]") {
  case_settings c = load_case_file(cases + "manoeuvre.yaml");
  c.propagation.events.front().stop = true;
  const report_section s = run_case(c).sections.front();
  CHECK(std::get<std::string>(scalar(s, "stopped by event")) == "raise (stop)");
  CHECK(number(s, "stop time") == 3600.0);
  const report_table& el = table(s, "elements");
  // the last row is the state after the burn (vis-viva as above, to < 1 m)
  const double gm = constants::earth_gm, r = 7000e3, v = std::sqrt(gm / r);
  const double a1 = 1.0 / (2.0 / r - (v + 10.0) * (v + 10.0) / gm);
  CHECK(cell(el, el.rows.size() - 1, "time") == 3600.0);
  CHECK(std::abs(cell(el, el.rows.size() - 1, "semi-major axis") * 1e3 - a1) < 1.0);
}

TEST_CASE("forces.gravity.file: a user .gfc propagates as the shipped model at the same degree", "[analyses][gravity]") {
  const case_settings from_file = load_case_file(cases + "gravity_file.yaml");
  CHECK(from_file.forces.gravity.model == gravity_model_kind::file);
  CHECK(from_file.forces.gravity.file == std::string(SATFORGE_TEST_DATA_DIR) + "/gravity/egm96_degree4.gfc");
  case_settings shipped = from_file;
  shipped.forces.gravity = {gravity_model_kind::egm96, 4, 4};
  const report_section a = run_case(from_file).sections.front();
  const report_section b = run_case(shipped).sections.front();
  const report_table& ta = table(a, "state_gcrf");
  const report_table& tb = table(b, "state_gcrf");
  REQUIRE(ta.rows.size() == tb.rows.size());
  // The file holds EGM96's coefficients to 4x4 unchanged (tests/data/gravity/README.md): the
  // same field, so the same propagation (to round-off).
  for (std::size_t k = 0; k < ta.rows.size(); ++k)
    for (std::size_t i = 2; i < 8; ++i)
      CHECK(std::get<double>(ta.rows[k][i]) == Approx(std::get<double>(tb.rows[k][i])).margin(1e-9));
  bool described = false;
  for (const std::string& note : a.notes) described = described || note.find("egm96_degree4.gfc") != std::string::npos;
  CHECK(described);
}
