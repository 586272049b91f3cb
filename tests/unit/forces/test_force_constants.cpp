// The model constants a user must match to compare with another tool (issue 11 item 7): the solar
// radiation pressure at 1 au and the Earth radius of the shadow (forces.srp.solar_pressure,
// forces.srp.earth_radius), and the Sun that Harris-Priester drag takes from the propagation's
// ephemeris. Expected values: M&G eq. 3.75 (the SRP law, linear in P), the shadow functions of
// bodies/shadow.hpp at the configured radius, and the standalone Harris-Priester model.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "satforge/atmosphere/harris_priester.hpp"
#include "satforge/bodies/analytic_ephemeris.hpp"
#include "satforge/bodies/shadow.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/forces/drag.hpp"
#include "satforge/forces/force_factory.hpp"
#include "satforge/frames/geodetic.hpp"
#include "satforge/propagation/numerical_propagator.hpp"

using namespace satforge;

namespace {

const epoch start = epoch::from_calendar(2023, 3, 21, 0, 0, 0.0);

/// SRP alone (point-mass gravity first, index 0), shadow `shadow`, pressure and radius as given.
built_force_model srp_model(double pressure, double radius, shadow_model shadow = shadow_model::conical) {
  force_settings f;
  f.gravity.model = gravity_model_kind::point_mass;
  f.srp.enabled = true;
  f.srp.shadow = shadow;
  f.srp.solar_pressure = pressure;
  f.srp.earth_radius = radius;
  spacecraft_settings sc;
  sc.mass = 50.0;
  sc.srp_area = 2.0;
  sc.reflectivity_coefficient = 1.5;
  return make_force_model(f, sc);
}

/// A context at `r` with the analytic Sun of `at`.
eval_context context_at(const vec3& r, const epoch& at = start) {
  eval_context c;
  c.at = at;
  c.r = r;
  c.mass = 50.0;
  c.sun_gcrf = sun_position_low_precision(at);
  return c;
}

}  // namespace

TEST_CASE("forces.srp.solar_pressure: the default is 1361 W/m^2 / c and the acceleration is linear in it",
          "[forces][srp][constants]") {
  const srp_settings d;
  // IAU 2015 B3 nominal total solar irradiance over c (constants.hpp): 4.5398e-6 N/m^2
  CHECK(d.solar_pressure == 1361.0 / 299792458.0);
  CHECK(d.solar_pressure == Approx(4.5398e-6).epsilon(1e-4));
  // A sunlit point (towards the Sun at 7000 km): no shadow.
  const eval_context c = context_at(7000e3 * sun_position_low_precision(start).normalized());
  const built_force_model ours = srp_model(d.solar_pressure, d.earth_radius);
  const built_force_model orekit = srp_model(4.56e-6, d.earth_radius);
  const vec3 a0 = ours.forces.term_acceleration(1, c);
  const vec3 a1 = orekit.forces.term_acceleration(1, c);
  // M&G eq. 3.75: a = P (AU / |r - s|)^2 Cr (A / m) (r - s) / |r - s|
  const vec3 d_sun = c.r - c.sun_gcrf;
  const double expected = d.solar_pressure * std::pow(constants::au / d_sun.norm(), 2) * 1.5 * 2.0 / 50.0;
  CHECK(a0.norm() == Approx(expected).epsilon(1e-14));
  CHECK(a0.normalized().dot(d_sun.normalized()) == Approx(1.0).epsilon(1e-15));
  // linear in P: the ratio is 4.56e-6 / P0 = 1.004449... to rounding (a few ulps)
  for (int i = 0; i < 3; ++i) CHECK(a1[i] / a0[i] == Approx(4.56e-6 / d.solar_pressure).epsilon(4e-16));
  CHECK(orekit.description.at(1).find("P(1 AU) = 4.56e-06 N/m^2") != std::string::npos);
  CHECK(srp_model(0.0, d.earth_radius).forces.term_acceleration(1, c).norm() == 0.0);
  CHECK_THROWS_AS(srp_model(-1e-6, d.earth_radius), invalid_input);
  CHECK_THROWS_AS(srp_model(std::nan(""), d.earth_radius), invalid_input);
}

TEST_CASE("forces.srp.earth_radius: the occulting sphere of the SRP shadow", "[forces][srp][constants]") {
  const vec3 sun = sun_position_low_precision(start);
  const vec3 e_sun = sun.normalized();
  const vec3 across = e_sun.cross(vec3::UnitZ()).normalized();
  const double r = 6878e3;
  // The point of the penumbra of the 6378136.3 m Earth where half the Sun is seen: bisection on
  // the angle from the Sun direction between pi/2 (sunlit) and pi (behind the Earth, umbra).
  auto position = [&](double angle) { return r * (std::cos(angle) * e_sun + std::sin(angle) * across); };
  double lo = pi / 2.0, hi = pi;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (conical_shadow(position(mid), sun) > 0.5 ? lo : hi) = mid;
  }
  const eval_context c = context_at(position(lo));
  const double default_radius = srp_settings{}.earth_radius;
  CHECK(default_radius == 6378136.3);  // EGM96 reference radius (constants::earth_radius)
  const double nu0 = conical_shadow(c.r, sun, default_radius);
  const double nu1 = conical_shadow(c.r, sun, constants::wgs84_a);
  REQUIRE(nu0 == Approx(0.5).margin(1e-6));
  REQUIRE(nu1 < nu0);  // a larger Earth hides more of the Sun
  const vec3 a0 = srp_model(4.56e-6, default_radius).forces.term_acceleration(1, c);
  const vec3 a1 = srp_model(4.56e-6, constants::wgs84_a).forces.term_acceleration(1, c);
  // The acceleration is nu times the unshadowed one: the ratio is the ratio of the shadow functions.
  CHECK(a1.norm() / a0.norm() == Approx(nu1 / nu0).epsilon(1e-13));
  CHECK(srp_model(4.56e-6, constants::wgs84_a).description.at(1).find("Earth radius 6378137 m") != std::string::npos);
  CHECK(srp_model(4.56e-6, constants::wgs84_a, shadow_model::none).forces.term_acceleration(1, c).norm() ==
        Approx(a0.norm() / nu0).epsilon(1e-13));
  CHECK_THROWS_AS(srp_model(4.56e-6, 0.0), invalid_input);
}

TEST_CASE("Harris-Priester drag takes the Sun of the propagation's environment", "[forces][drag][constants]") {
  force_settings f;
  f.gravity.model = gravity_model_kind::point_mass;
  f.drag.enabled = true;
  atmosphere_settings air;
  air.model = atmosphere_kind::harris_priester;
  spacecraft_settings sc;
  const built_force_model model = make_force_model(f, sc, air);
  CHECK((model.forces.requirements() & needs_sun) != 0u);  // the drag term asks for the Sun
  CHECK(model.description.back().find("Sun and Moon: JPL DE421") != std::string::npos);
  const harris_priester_atmosphere standalone(harris_priester_atmosphere::default_exponent);
  // The density the drag term used: |a| = 1/2 rho Cd A/m |v_rel|^2.
  auto drag_density = [&](const eval_context& c) {
    const vec3 v_rel = velocity_relative_to_atmosphere(c.r, c.v, c.gcrf_to_itrf, c.earth_rotation_rate);
    return model.forces.term_acceleration(1, c).norm() / (0.5 * sc.drag_coefficient * sc.drag_area / sc.mass * v_rel.squaredNorm());
  };
  environment_provider analytic = make_environment(eop_table{}, ephemeris_source::analytic);
  environment_provider de421 = make_environment(eop_table{}, ephemeris_source::de421);
  // A 500 km polar circular orbit over one day, every 5 min.
  double worst = 0.0;
  for (double t = 0.0; t <= 86400.0; t += 300.0) {
    const double u = 2.0 * pi * t / 5677.0;
    eval_context c;
    c.at = start + t;
    c.r = 6878e3 * vec3(std::cos(u), 0.3 * std::sin(u), 0.95 * std::sin(u)).normalized();
    c.v = 7612.0 * vec3(-std::sin(u), 0.3 * std::cos(u), 0.95 * std::cos(u)).normalized();
    c.mass = sc.mass;
    // The analytic environment: the same Sun series and (zero-EOP) rotation as the standalone
    // model, so the same density to rounding.
    analytic.fill(c, needs_earth_orientation | needs_sun);
    const vec3 r_itrf = c.gcrf_to_itrf * c.r;
    CHECK(drag_density(c) == Approx(standalone.density(c.at, r_itrf)).epsilon(1e-14));
    // DE421: the density of the bulge about the DE421 Sun.
    de421.fill(c, needs_earth_orientation | needs_sun);
    const double rho = drag_density(c);
    CHECK(rho == Approx(standalone.density_with_sun(c.gcrf_to_itrf * c.r, c.gcrf_to_itrf * c.sun_gcrf)).epsilon(1e-14));
    worst = std::max(worst, std::abs(rho / standalone.density(c.at, c.gcrf_to_itrf * c.r) - 1.0));
  }
  // The analytic Sun's direction error (worst 0.6', analytic_ephemeris.hpp) moves the bulge:
  // measured here 8.6e-5 at worst over the day (the 9e-5).
  WARN("Harris-Priester density, DE421 Sun vs the standalone model's analytic Sun, 500 km, 1 day: worst " << worst);
  CHECK(worst > 1e-6);
  CHECK(worst < 2e-4);
}
