// The worst-case (hand) torque budget against the IAC 2004 microsatellite paper
// ("Microsatellite in LEO to MEO orbits: mission analysis and control stability", IAC-04-IAF-W.P.03, sec. C.1 eq. 5, D.1 eqs. 8-10, D.2 eqs.
// 11-13 and their footnotes) and closed forms.
#include <catch2/catch.hpp>

#include <cmath>

#include "satforge/attitude/gravity_gradient.hpp"
#include "satforge/attitude/worst_case_torques.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/spacecraft/box_panels.hpp"

using namespace satforge;

namespace {
constexpr double cm = 0.01;
// Paper's constants (sec. C.1): mu = 3.986012e5 km^3/s^2, R_E = 6378.145 km, h = 400 km.
constexpr double paper_mu = 3.986012e14;
constexpr double paper_radius = 6378.145e3 + 400e3;

worst_case_inputs microsat_inputs() {
  worst_case_inputs in;
  in.panels = box_panels(46.8 * cm, 46.8 * cm, 68.0 * cm, vec3::Zero(), {2.0, 1.0, 0.0, 0.0});
  // Centre of mass of the paper (sec. A.4); the inertia is illustrative (only gravity gradient uses it).
  in.mass = make_mass_properties(55.0, vec3(22.04, 24.66, 33.14) * cm, vec3(2.0, 2.1, 1.5).asDiagonal());
  in.gm = paper_mu;
  in.orbit_radius = paper_radius;
  in.density = 2.8031e-12;                               // paper sec. D.1 (US 1976 at 400 km)
  in.speed = std::sqrt(paper_mu / paper_radius);         // paper eq. 5
  in.velocity_direction = vec3::UnitX();                 // paper sec. D.1: moving along +x
  in.solar_pressure = 4.5e-6;                            // paper sec. D.2 (Sidi 1997)
  in.sun_direction = -vec3::UnitY();                     // paper sec. D.2: the Sun along the pitch axis, on the y = 0 face
  return in;
}
}  // namespace

TEST_CASE("microsat worst case: the paper's drag, SRP and torques", "[attitude][worst_case][microsat]") {
  // Circular velocity 7.67 km/s (paper eq. 5).
  CHECK(std::sqrt(paper_mu / paper_radius) == Approx(7670.0).epsilon(0.01));
  worst_case_inputs in = microsat_inputs();
  // The paper's S = 0.337 m^2 for both drag and SRP (sec. D.1, and S_P = P A = 1.517e-6 N gives
  // A = 0.3371 m^2): NOT the 46.8 x 68.0 cm = 0.318 m^2 face of its own box (sec. A.1), an
  // inconsistency of the paper; the reference area reproduces its figures.
  in.drag_area = 0.337;
  in.srp_area = 0.337;
  const worst_case_budget b = compute_worst_case_torques(in);
  CHECK(b.aerodynamic.force == Approx(5.56e-5).epsilon(0.01));           // eq. 9
  // Arm: the paper prints 24.79 cm but its own CP (46.8, 23.4, 34) cm and CM (22.04, 24.66, 33.14)
  // cm give sqrt(24.76^2 + 1.26^2 + 0.86^2) = 24.807 cm (footnote * is inconsistent by 0.07 %).
  CHECK(b.aerodynamic.arm.norm() == Approx(0.24807).epsilon(1e-4));
  CHECK(b.aerodynamic.arm.norm() == Approx(0.2479).epsilon(0.01));
  CHECK(b.aerodynamic.torque == Approx(1.378e-5).epsilon(0.01));         // eq. 10
  CHECK(b.solar_radiation.force == Approx(1.517e-6).epsilon(0.01));      // eq. 12
  CHECK(b.solar_radiation.arm.norm() == Approx(0.2471).epsilon(1e-3));   // footnote +: 24.71 cm
  CHECK(b.solar_radiation.torque == Approx(3.747e-7).epsilon(0.01));     // eq. 13
  // The panel model's physical torque arm x F is much smaller: the flow is almost along the arm
  // (only the 1.26 cm and 0.86 cm offsets act): |arm x F| = F sqrt(1.26^2 + 0.86^2) cm.
  CHECK(b.aerodynamic.torque_vector.norm() ==
        Approx(b.aerodynamic.force * std::hypot(1.26, 0.86) * cm).epsilon(1e-9));
  CHECK(b.total == Approx(b.aerodynamic.torque + b.solar_radiation.torque + b.gravity_gradient.torque).epsilon(1e-14));
}

TEST_CASE("microsat worst case from its own geometry: 0.318 m^2 face", "[attitude][worst_case][microsat]") {
  const worst_case_budget b = compute_worst_case_torques(microsat_inputs());
  // D = 1/2 rho v^2 Cd A with A = 0.468 x 0.680 m^2 (5.6 % below the paper's 0.337 m^2).
  const double v2 = paper_mu / paper_radius;
  CHECK(b.aerodynamic.area == Approx(0.468 * 0.68).epsilon(1e-14));
  CHECK(b.aerodynamic.force == Approx(0.5 * 2.8031e-12 * v2 * 2.0 * 0.468 * 0.68).epsilon(1e-12));
  CHECK(b.solar_radiation.force == Approx(4.5e-6 * 0.468 * 0.68).epsilon(1e-12));
}

TEST_CASE("worst case: gravity gradient, magnetic and the direction search", "[attitude][worst_case]") {
  worst_case_inputs in = microsat_inputs();
  in.residual_dipole = vec3(0.0, 0.3, 0.4);
  in.field_max = 3.5e-5;
  in.velocity_direction = vec3::Zero();  // search
  const worst_case_budget b = compute_worst_case_torques(in);
  CHECK(b.magnetic.torque == Approx(0.5 * 3.5e-5).epsilon(1e-14));  // |m| B_max
  CHECK(b.gravity_gradient.torque ==
        Approx(1.5 * paper_mu / std::pow(paper_radius, 3) * (2.1 - 1.5)).epsilon(1e-12));  // theta = 45 deg
  // The search finds at least the face-on value (+x is one of the searched directions).
  const worst_case_budget face = compute_worst_case_torques(microsat_inputs());
  CHECK(b.aerodynamic.torque >= face.aerodynamic.torque);
  in.velocity_direction = vec3(0, 0, 1e-3);
  in.panels = {make_panel(1.0, vec3::UnitX(), vec3::Zero(), {})};
  CHECK_THROWS_AS(compute_worst_case_torques(in), invalid_input);  // no panel faces +z
  in = microsat_inputs();
  in.density = -1.0;
  CHECK_THROWS_AS(compute_worst_case_torques(in), invalid_input);
}
