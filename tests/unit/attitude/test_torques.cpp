// Unit tests of attitude/panel_torques.hpp, gravity_gradient.hpp, magnetic_torque.hpp and
// attitude_profile.hpp. Expected values: closed forms stated at each check (flat-plate drag and
// radiation pressure face-on, Montenbruck & Gill 2000 sec. 3.4.2; the gravity-gradient torque of a
// principal-axis-aligned body, 3 mu / (2 r^3) (Iz - Iy) sin 2 theta; m x B by components).
#include <catch2/catch.hpp>

#include <cmath>

#include "satforge/attitude/attitude_profile.hpp"
#include "satforge/attitude/gravity_gradient.hpp"
#include "satforge/attitude/magnetic_torque.hpp"
#include "satforge/attitude/panel_torques.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/math.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/spacecraft/box_panels.hpp"

using namespace satforge;

namespace {
constexpr double cm = 0.01;
// The IAC 2004 microsatellite case (46.8 x 46.8 x 68.0 cm, corner at the origin) and its
// centre of mass (22.04, 24.66, 33.14) cm (paper sec. A.4).
std::vector<panel> microsat_box(const surface_properties& s = {2.0, 1.0, 0.0, 0.0}) {
  return box_panels(46.8 * cm, 46.8 * cm, 68.0 * cm, vec3::Zero(), s);
}
const vec3 microsat_cm(22.04 * cm, 24.66 * cm, 33.14 * cm);
}  // namespace

TEST_CASE("gravity gradient: 3 mu/(2 r^3) (Iz - Iy) sin 2 theta for a principal-axis-aligned body", "[attitude][gravity_gradient]") {
  const double mu = constants::earth_gm, r = 6778.137e3;
  const mat3 j = vec3(2.0, 3.0, 5.5).asDiagonal();
  for (double theta_deg : {0.0, 10.0, 30.0, 45.0, 60.0, 135.0}) {
    const double theta = theta_deg * deg;
    // The local vertical tilted by theta about body x: r = r (0, sin theta, cos theta).
    const vec3 t = gravity_gradient_torque(mu, r * vec3(0.0, std::sin(theta), std::cos(theta)), j);
    const double expected = 3.0 * mu / (2.0 * r * r * r) * (5.5 - 3.0) * std::sin(2.0 * theta);
    CHECK(t.x() == Approx(expected).margin(1e-22));
    CHECK(t.y() == Approx(0.0).margin(1e-22));
    CHECK(t.z() == Approx(0.0).margin(1e-22));
  }
  // Worst case at 45 deg over the largest and smallest moments: 3 mu / (2 r^3) (5.5 - 2).
  CHECK(gravity_gradient_worst_case(mu, r, vec3(2.0, 3.0, 5.5), pi / 4.0) ==
        Approx(1.5 * mu / (r * r * r) * 3.5).epsilon(1e-14));
}

TEST_CASE("gravity gradient from the full tensor is frame-covariant", "[attitude][gravity_gradient]") {
  // T(R J R^T, R r) = R T(J, r) for any rotation R (the torque is a vector).
  const mat3 j = (mat3() << 2.0, 0.1, -0.2, 0.1, 3.0, 0.3, -0.2, 0.3, 4.0).finished();
  const mat3 rot = (Eigen::AngleAxisd(0.7, vec3(1, 2, 3).normalized())).toRotationMatrix();
  const vec3 r(4000e3, 3000e3, 4500e3);
  const vec3 a = rot * gravity_gradient_torque(constants::earth_gm, r, j);
  const vec3 b = gravity_gradient_torque(constants::earth_gm, rot * r, rot * j * rot.transpose());
  CHECK((a - b).norm() < 1e-12 * a.norm());
  CHECK_THROWS_AS(gravity_gradient_torque(constants::earth_gm, vec3::Zero(), j), invalid_input);
}

TEST_CASE("magnetic torque is m x B", "[attitude][magnetic]") {
  // z x x = y; (1, 2, 3) x (4e-5, -5e-5, 6e-5) = (2*6 - 3*(-5), 3*4 - 1*6, 1*(-5) - 2*4) e-5.
  CHECK((magnetic_torque(vec3(0, 0, 2), vec3(3e-5, 0, 0)) - vec3(0, 6e-5, 0)).norm() < 1e-20);
  CHECK((magnetic_torque(vec3(1, 2, 3), vec3(4e-5, -5e-5, 6e-5)) - vec3(27e-5, 6e-5, -13e-5)).norm() < 1e-19);
  CHECK_THROWS_AS(magnetic_torque(vec3(NAN, 0, 0), vec3::Zero()), invalid_input);
}

TEST_CASE("aerodynamic load face-on: D = 1/2 rho v^2 Cd A at the face centre", "[attitude][aerodynamic]") {
  const std::vector<panel> box = microsat_box();
  const double rho = 2.8031e-12, v = 7668.0;
  // Flying along +x: only the +x face (46.8 x 68.0 cm, centre (46.8, 23.4, 34) cm) meets the flow.
  const panel_load l = aerodynamic_load(box, microsat_cm, vec3(v, 0, 0), rho);
  const double area = 0.468 * 0.680;
  const double d = 0.5 * rho * v * v * 2.0 * area;
  CHECK(l.projected_area == Approx(area).epsilon(1e-14));
  CHECK((l.force - vec3(-d, 0, 0)).norm() < 1e-12 * d);
  CHECK((l.centre_of_pressure - vec3(46.8, 23.4, 34.0) * cm).norm() < 1e-14);
  const vec3 expected_torque = (vec3(46.8, 23.4, 34.0) * cm - microsat_cm).cross(vec3(-d, 0, 0));
  CHECK((l.torque - expected_torque).norm() < 1e-12 * d);
  // At 45 deg in the x-y plane two faces share the flow: F = q Cd (A_x + A_y) cos 45 along -v^.
  const panel_load l45 = aerodynamic_load(box, microsat_cm, v * vec3(1, 1, 0).normalized(), rho);
  CHECK(l45.force.norm() == Approx(0.5 * rho * v * v * 2.0 * 2.0 * area * std::sqrt(0.5)).epsilon(1e-12));
  CHECK(aerodynamic_load(box, microsat_cm, vec3::Zero(), rho).force.norm() == 0.0);
  CHECK_THROWS_AS(aerodynamic_load(box, microsat_cm, vec3(v, 0, 0), -1.0), invalid_input);
}

TEST_CASE("radiation load face-on: absorbing P A, specular 2 P A, diffuse (1 + 2/3) P A", "[attitude][srp]") {
  const double p = 4.5e-6, area = 0.468 * 0.680;
  // Sun along -y: the -y face (centre (23.4, 0, 34) cm) is lit; photons push along +y.
  for (const auto& [surface, factor] : {std::pair{surface_properties{2.0, 1.0, 0.0, 0.0}, 1.0},
                                        std::pair{surface_properties{2.0, 0.0, 1.0, 0.0}, 2.0},
                                        std::pair{surface_properties{2.0, 0.0, 0.0, 1.0}, 1.0 + 2.0 / 3.0},
                                        std::pair{surface_properties{2.0, 0.5, 0.3, 0.2}, 1.0 + 0.3 + 0.2 * 2.0 / 3.0}}) {
    const panel_load l = solar_radiation_load(microsat_box(surface), microsat_cm, vec3(0, -1, 0), p);
    CHECK((l.force - vec3(0, factor * p * area, 0)).norm() < 1e-12 * p * area);
    CHECK((l.centre_of_pressure - vec3(23.4, 0.0, 34.0) * cm).norm() < 1e-14);
  }
  // Absorbing plate at incidence theta: F = P A cos(theta) along -s^ (M&G sec. 3.4.2).
  const panel plate = make_panel(2.0, vec3::UnitZ(), vec3::Zero(), {2.0, 1.0, 0.0, 0.0});
  const vec3 s = vec3(std::sin(0.5), 0, std::cos(0.5));
  const panel_load l = solar_radiation_load({plate}, vec3::Zero(), s, p);
  CHECK((l.force + p * 2.0 * std::cos(0.5) * s).norm() < 1e-20);
  CHECK_THROWS_AS(solar_radiation_load({plate}, vec3::Zero(), vec3::Zero(), p), invalid_input);
}

TEST_CASE("attitude profiles: nadir is CCSDS LVLH, Sun pointing points the chosen axis", "[attitude][profile]") {
  const cartesian_state s{vec3(7000e3, 0, 0), vec3(0, 7.5e3, 0)};
  const mat3 nadir = body_to_gcrf({}, s, vec3(0, constants::au, 0));
  // Body x along v, z towards the centre, y = -h^.
  CHECK((nadir.col(0) - vec3::UnitY()).norm() < 1e-14);
  CHECK((nadir.col(2) + vec3::UnitX()).norm() < 1e-14);
  CHECK((nadir.col(1) + vec3::UnitZ()).norm() < 1e-14);
  attitude_profile_settings sun;
  sun.profile = attitude_profile::sun_pointing;
  sun.sun_axis = -vec3::UnitY();
  const vec3 r_sun(1e11, 5e10, 2e10);
  const mat3 m = body_to_gcrf(sun, s, r_sun);
  CHECK((m * -vec3::UnitY() - (r_sun - s.r).normalized()).norm() < 1e-14);
  CHECK((m.transpose() * m - mat3::Identity()).norm() < 1e-14);
  CHECK(m.determinant() == Approx(1.0).epsilon(1e-14));
  attitude_profile_settings skew;
  skew.profile = attitude_profile::inertial;
  skew.inertial_body_to_gcrf = 2.0 * mat3::Identity();
  CHECK_THROWS_AS(body_to_gcrf(skew, s, r_sun), invalid_input);
  CHECK(parse_attitude_profile("lvlh") == attitude_profile::nadir);
  CHECK_THROWS_AS(parse_attitude_profile("spin"), invalid_input);
}

TEST_CASE("attitude profiles: the default secondary axis is x, y for a sun axis along x", "[attitude][profile]") {
  // The TRIAD needs the two body axes not parallel (Markley & Crassidis 2014, sec. 5.2.1).
  CHECK(default_secondary_axis(vec3::UnitZ()) == vec3::UnitX());
  CHECK(default_secondary_axis(vec3(0.0, -2.0, 0.0)) == vec3::UnitX());
  CHECK(default_secondary_axis(vec3::UnitX()) == vec3::UnitY());
  CHECK(default_secondary_axis(vec3(-3.0, 0.0, 0.0)) == vec3::UnitY());
  CHECK(default_secondary_axis(vec3(1.0, 1e-7, 0.0)) == vec3::UnitY());  // within 1e-6 rad of x
  CHECK(default_secondary_axis(vec3(1.0, 1e-5, 0.0)) == vec3::UnitX());  // 1e-5 rad away: x will do
  // A sun-pointing profile with +x to the Sun works with it (x as secondary would throw).
  attitude_profile_settings sun;
  sun.profile = attitude_profile::sun_pointing;
  sun.sun_axis = vec3::UnitX();
  CHECK_THROWS_AS(body_to_gcrf(sun, {vec3(7000e3, 0, 0), vec3(0, 7.5e3, 0)}, vec3(1e11, 5e10, 2e10)), invalid_input);
  sun.secondary_axis = default_secondary_axis(sun.sun_axis);
  const mat3 m = body_to_gcrf(sun, {vec3(7000e3, 0, 0), vec3(0, 7.5e3, 0)}, vec3(1e11, 5e10, 2e10));
  CHECK((m.transpose() * m - mat3::Identity()).norm() < 1e-14);
}
