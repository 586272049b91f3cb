// The averaged (semi-analytic) propagator: its averaged Gauss equations against the closed-form
// J2 secular rates and King-Hele's circular decay, its integration against an independent
// quadrature of the decay law, and its lifetimes against the numerical propagator run to re-entry.
#include <catch2/catch.hpp>

#include <cmath>

#include "satforge/atmosphere/exponential.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/elements/keplerian.hpp"
#include "satforge/forces/drag.hpp"
#include "satforge/forces/gravity_terms.hpp"
#include "satforge/gravity/zonal.hpp"
#include "satforge/meanelements/brouwer_lyddane.hpp"
#include "satforge/meanelements/brouwer_secular.hpp"
#include "satforge/propagation/averaged_propagator.hpp"
#include "satforge/propagation/j2_secular_propagator.hpp"
#include "satforge/propagation/numerical_propagator_impl.hpp"
#include "satforge/propagation/orbit_events.hpp"

using namespace satforge;

namespace {

const double gm = constants::egm96_gm;
const epoch j2000 = epoch::parse("2000-01-01T11:58:55.816Z");  // J2000.0 (TT 12:00)

/// J2 about the GCRF z axis: the closed-form secular rates refer to the frame of the elements, so
/// the test's field has no Earth-orientation tilt (the library's zonal_term rotates into ITRF).
struct gcrf_zonal_term {
  int max_degree = 2;
  vec3 acceleration(const eval_context& c) const {
    return zonal_acceleration(c.r, gm, constants::egm96_radius, egm96_zonal_coefficients(), max_degree);
  }
};

/// Rates of (a, e, i, raan, argp) from the rates of (a, h, k, p, q).
struct classical_rates {
  double a, e, i, raan, argp;
};
classical_rates classical(const averaged_elements& x, const averaged_rates& d) {
  const double e = x.eccentricity(), t = std::hypot(x.p, x.q);
  const double e_dot = (x.h * d.h + x.k * d.k) / e;
  const double t_dot = (x.p * d.p + x.q * d.q) / t;
  const double raan_dot = (x.q * d.p - x.p * d.q) / (t * t);
  const double periapsis_longitude_dot = (x.k * d.h - x.h * d.k) / (e * e);
  return {d.semi_major_axis, e_dot, 2.0 * t_dot / (1.0 + t * t), raan_dot, periapsis_longitude_dot - raan_dot};
}

const double earth_rotation = 7.292115146706979e-5;  // [rad/s] IERS conventions, LOD = 0

/// King-Hele's circular-orbit decay in a rotating atmosphere, equatorial prograde orbit:
/// da/dt = -rho(a) B sqrt(mu a) (1 - omega a / v)^2, B = Cd A / m, v = sqrt(mu / a) (King-Hele,
/// "Satellite Orbits in an Atmosphere", 1987, eq. 4.11 with the rotation factor F of sec. 4.3:
/// for i = 0 the relative speed is v - omega a exactly, so the factor is exact).
double king_hele_rate(const simple_exponential_atmosphere& air, double a, double ballistic) {
  const double v = std::sqrt(gm / a);
  return -air.density_at_height(a - constants::wgs84_a) * ballistic * std::sqrt(gm * a) *
         std::pow(1.0 - earth_rotation * a / v, 2);
}

}  // namespace

TEST_CASE("averaged rates: J2 alone gives the closed-form secular rates and no change of a, e, i", "[averaged]") {
  force_model_set f;
  f.add(point_mass_term{gm});
  f.add(gcrf_zonal_term{});
  environment_provider environment = make_environment(eop_table{}, ephemeris_source::analytic);
  for (const double e : {0.001, 0.05, 0.3}) {
    const auto kep = keplerian_elements::from_semi_major_axis(7000e3, e, 50 * deg, 30 * deg, 40 * deg, 0.0);
    const averaged_elements x = averaged_elements::from_keplerian(kep);
    const classical_rates r = classical(x, averaged_element_rates(x, j2000, 1.0, f, gm, environment, 64));
    // Vallado 4th ed. eqs. 9-39..9-41 (j2_secular_rates_of, itself checked against them).
    const j2_secular_rates expected = j2_secular_rates_of(kep);
    CHECK(r.raan == Approx(expected.raan).epsilon(1e-10));
    CHECK(r.argp == Approx(expected.argument_of_periapsis).epsilon(1e-10));
    const double scale = std::abs(expected.raan);  // J2's secular scale [rad/s]
    CHECK(std::abs(r.a) / 7000e3 < 1e-12 * scale);
    CHECK(std::abs(r.e) < 1e-12 * scale);
    CHECK(std::abs(r.i) < 1e-12 * scale);
  }
}

TEST_CASE("averaged rates: J3's long-period eccentricity change vanishes at the frozen perigee (90 deg)", "[averaged]") {
  // First-order J3 (Lagrange's equations with the averaged J3 potential, e.g. Vallado 4th ed.
  // sec. 11.4.3 on frozen orbits): de/dt is proportional to cos(omega) sin(i) (1 - 5/4 sin^2 i),
  // zero at omega = 90 deg, and changes sign with cos(omega).
  force_model_set f;
  f.add(point_mass_term{gm});
  f.add(gcrf_zonal_term{3});
  environment_provider environment = make_environment(eop_table{}, ephemeris_source::analytic);
  const auto rates_at = [&](double argp) {
    const auto kep = keplerian_elements::from_semi_major_axis(7178e3, 0.001, 98 * deg, 0.0, argp, 0.0);
    const averaged_elements x = averaged_elements::from_keplerian(kep);
    return classical(x, averaged_element_rates(x, j2000, 1.0, f, gm, environment, 64));
  };
  const double n = std::sqrt(gm / std::pow(7178e3, 3));
  const double p = 7178e3 * (1.0 - 1e-6);
  const double si = std::sin(98 * deg);
  // |de/dt| at omega = 0: (3/2) n |J3| (R/p)^3 sin i (1 - 5/4 sin^2 i) (the closed form's magnitude)
  const double magnitude = 1.5 * n * std::abs(egm96_zonal_coefficients()[3]) * std::pow(constants::egm96_radius / p, 3) *
                           si * std::abs(1.0 - 1.25 * si * si);
  CHECK(std::abs(rates_at(0.0).e) == Approx(magnitude).epsilon(2e-3));
  CHECK(std::abs(rates_at(90 * deg).e) < 1e-6 * magnitude);
  CHECK(rates_at(180 * deg).e == Approx(-rates_at(0.0).e).epsilon(1e-6));
}

TEST_CASE("averaged rates: King-Hele circular decay in a rotating exponential atmosphere", "[averaged]") {
  // Vallado 4th ed. Table 8-4, the 300 km band: rho0 = 2.418e-11 kg/m^3, H = 53.628 km.
  const simple_exponential_atmosphere air(2.418e-11, 300e3, 53.628e3);
  force_model_set f;
  f.add(point_mass_term{gm});
  f.add(drag_term<simple_exponential_atmosphere>{air, 2.2, 0.01});  // 1 kg: B = 0.022 m^2/kg
  environment_provider environment = make_environment(eop_table{}, ephemeris_source::analytic);
  for (const double height : {250e3, 300e3, 400e3, 600e3}) {
    const double a = constants::wgs84_a + height;
    const averaged_elements x = averaged_elements::from_keplerian(keplerian_elements::from_semi_major_axis(a, 0.0, 0.0, 0.0, 0.0, 0.0));
    const averaged_rates r = averaged_element_rates(x, j2000, 1.0, f, gm, environment, 64);
    // The ITRF equator is tilted from GCRF's by nutation at J2000 (~5e-5 rad): 1e-6 covers it.
    CHECK(r.semi_major_axis == Approx(king_hele_rate(air, a, 0.022)).epsilon(1e-6));
    CHECK(std::hypot(r.h, r.k) < 1e-6 * std::abs(r.semi_major_axis) / a);  // stays circular
  }
}

TEST_CASE("averaged propagation: circular decay to re-entry against a quadrature of King-Hele's law", "[averaged]") {
  const simple_exponential_atmosphere air(2.418e-11, 300e3, 53.628e3);
  force_model_set f;
  f.add(point_mass_term{gm});
  f.add(drag_term<simple_exponential_atmosphere>{air, 2.2, 0.01});
  averaged_propagator_settings tight;
  tight.relative_tolerance = 1e-11;
  tight.semi_major_axis_tolerance = 1e-4;
  tight.element_tolerance = 1e-13;
  averaged_propagator p(f, gm, tight, make_environment(eop_table{}, ephemeris_source::analytic));
  averaged_propagator p_default(f, gm, {}, make_environment(eop_table{}, ephemeris_source::analytic));
  const double a0 = constants::wgs84_a + 300e3;
  const averaged_elements x0 = averaged_elements::from_keplerian(keplerian_elements::from_semi_major_axis(a0, 0.0, 0.0, 0.0, 0.0, 0.0));
  const auto r = p.propagate(j2000, x0, 1.0, {0.0, 365 * 86400.0});
  REQUIRE(r.reentered);
  CHECK(r.final_elements.perigee_radius() - constants::wgs84_a == Approx(120e3).margin(1e-3));
  // Independent: t = Int_{a_stop}^{a0} da / |da/dt| by Simpson's rule (20,000 intervals).
  const double a1 = constants::wgs84_a + 120e3;
  const int intervals = 20000;
  const double step = (a0 - a1) / intervals;
  double integral = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double w = (i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    integral += w / std::abs(king_hele_rate(air, a1 + i * step, 0.022));
  }
  const double lifetime = integral * step / 3.0;
  CHECK(r.final_time == Approx(lifetime).epsilon(1e-5));
  // The default tolerances (metres in a) give the lifetime to 1.7e-4 (measured).
  CHECK(p_default.propagate(j2000, x0, 1.0, {0.0, 365 * 86400.0}).final_time == Approx(lifetime).epsilon(5e-4));
}

TEST_CASE("averaged against numerical propagation to re-entry: J2 + drag, circular and eccentric", "[averaged]") {
  const simple_exponential_atmosphere air(2.418e-11, 300e3, 53.628e3);
  force_model_set f;
  f.add(point_mass_term{gm});
  f.add(zonal_term{});
  f.add(drag_term<simple_exponential_atmosphere>{air, 2.2, 0.01});
  const epoch start = epoch::parse("2023-03-21T00:00:00Z");
  struct scenario {
    double perigee_height, eccentricity;
  };
  for (const scenario s : {scenario{300e3, 0.0}, scenario{350e3, 0.0}, scenario{250e3, 0.01}}) {
    const double a = (constants::wgs84_a + s.perigee_height) / (1.0 - s.eccentricity);
    const cartesian_state s0 =
        keplerian_to_cartesian(keplerian_elements::from_semi_major_axis(a, s.eccentricity, 51.6 * deg, 20 * deg, 30 * deg, 0.0), gm);
    // Numerical: osculating state to a geodetic height of 120 km.
    numerical_propagator<force_model_set> numerical(f, {}, make_environment(eop_table{}, ephemeris_source::analytic));
    orbit_event down = altitude_event(120e3, {}, event_direction::decreasing);
    down.handler = [](const epoch&, cartesian_state&, double&, bool) { return event_action::stop; };
    const auto n = numerical.propagate(start, s0, 1.0, {0.0, 400 * 86400.0}, {down});
    REQUIRE(n.stopped_by_event);
    // Averaged: the Brouwer-Lyddane mean state to a mean perigee altitude of 120 km.
    const averaged_elements x0 = averaged_elements::from_keplerian(mean_as_keplerian(cartesian_to_brouwer_mean(s0)));
    averaged_propagator averaged(f, gm, {}, make_environment(eop_table{}, ephemeris_source::analytic));
    const auto r = averaged.propagate(start, x0, 1.0, {0.0, 400 * 86400.0});
    REQUIRE(r.reentered);
    INFO("perigee " << s.perigee_height / 1e3 << " km, e = " << s.eccentricity << ": numerical " << n.final_time / 86400.0
                    << " d, averaged " << r.final_time / 86400.0 << " d");
    // Measured: +1.2 % (300 km), +1.3 % (350 km), +1.2 % (250 km, e = 0.01). Without J2 in both the
    // differences are -0.08 %, -0.01 %, -0.26 %: the rest is J2's short-period motion (radius swings
    // of kilometres) seen by an exponential density, which first-order averaging over the mean orbit
    // leaves out (J2 itself shortens these lives by ~7 %). The issue asks for 5 %.
    CHECK(r.final_time == Approx(n.final_time).epsilon(0.02));
  }
}

TEST_CASE("averaged propagator: bad input", "[averaged]") {
  force_model_set f;
  f.add(point_mass_term{gm});
  averaged_propagator p(f, gm);
  const auto low = averaged_elements::from_keplerian(keplerian_elements::from_semi_major_axis(constants::wgs84_a + 100e3, 0.0, 0.0, 0.0, 0.0, 0.0));
  CHECK_THROWS_WITH(p.propagate(j2000, low, 1.0, {0.0, 86400.0}),
                    Catch::Contains("mean perigee altitude 100.000000 km is not above the stop altitude 120.000000 km"));
  const auto ok = averaged_elements::from_keplerian(keplerian_elements::from_semi_major_axis(7000e3, 0.0, 0.0, 0.0, 0.0, 0.0));
  CHECK_THROWS_AS(p.propagate(j2000, ok, 0.0, {0.0, 86400.0}), invalid_input);
  CHECK_THROWS_AS(p.propagate(j2000, ok, 1.0, {0.0, -1.0}), invalid_input);
  averaged_propagator_settings few;
  few.quadrature_points = 4;
  CHECK_THROWS_AS(averaged_propagator(f, gm, few), invalid_input);
}
