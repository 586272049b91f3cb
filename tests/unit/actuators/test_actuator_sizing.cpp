// Actuator sizing against the IAC 2004 microsatellite paper
// ("Microsatellite in LEO to MEO orbits: mission analysis and control stability", IAC-04-IAF-W.P.03, sec. D.5: eqs. 15, 18-20, Table 4) and the
// closed form of the detumbling estimate.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "satforge/actuators/detumbling.hpp"
#include "satforge/actuators/magnetorquer_sizing.hpp"
#include "satforge/actuators/reaction_wheel_sizing.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/math.hpp"
#include "satforge/core/errors.hpp"

using namespace satforge;

namespace {
// 400 km circular orbit with the paper's constants (sec. C.1): P = 2 pi sqrt(a^3 / mu).
const double paper_period = 2.0 * pi * std::sqrt(std::pow(6778.145e3, 3) / 3.986012e14);
}  // namespace

TEST_CASE("wheel saturation: about 80 h (52 orbits) for 4 N m s against 1.378e-5 N m", "[actuators][wheel][microsat]") {
  wheel_sizing_inputs in;
  in.disturbance_torque = 1.378e-5;  // paper eq. 10
  in.secular_torque = 1.378e-5;      // paper: T_W = T_A, a constant torque
  in.orbit_period = paper_period;
  in.momentum_capacity = 4.0;        // paper sec. D.5
  const wheel_sizing w = size_reaction_wheel(in);
  // 4 / 1.378e-5 = 290,276 s = 80.6 h ("about 80 hours"), 52.3 orbits ("once every 52 orbits").
  CHECK(w.time_to_saturation / 3600.0 == Approx(80.0).epsilon(0.01));
  CHECK(w.orbits_to_saturation == Approx(52.0).epsilon(0.01));
  CHECK(w.required_torque == Approx(1.378e-5).epsilon(1e-14));
  in.torque_margin = 1.0;
  in.cyclic_momentum = 1.0;
  const wheel_sizing m = size_reaction_wheel(in);
  CHECK(m.required_torque == Approx(2.756e-5).epsilon(1e-14));
  CHECK(m.time_to_saturation == Approx(3.0 / 1.378e-5).epsilon(1e-14));  // (4 - 1) / T
  in.secular_torque = 0.0;
  CHECK(size_reaction_wheel(in).time_to_saturation == std::numeric_limits<double>::infinity());
  in.momentum_capacity = 0.0;
  CHECK_THROWS_AS(size_reaction_wheel(in), invalid_input);
}

TEST_CASE("magnetorquers: 0.017 A m^2 for SRP, 3.60e-4 N m and 17 A m^2 to unload in two orbits", "[actuators][magnetorquer][microsat]") {
  CHECK(magnetorquer_dipole(3.747e-7, 2.2e-5) == Approx(0.017).epsilon(0.01));  // eq. 18
  const unloading_sizing u = size_momentum_unloading(4.0, 2.0 * paper_period, 1.378e-5, 2.2e-5);
  CHECK(u.unloading_torque == Approx(3.60e-4).epsilon(0.01));  // eq. 19
  CHECK(u.dipole == Approx(17.0).epsilon(0.01));               // eq. 20
  CHECK(magnetorquer_dipole(1e-6, 2e-5, 0.5) == Approx(0.075).epsilon(1e-14));
  CHECK_THROWS_AS(magnetorquer_dipole(1e-6, 0.0), invalid_input);
  CHECK_THROWS_AS(size_momentum_unloading(4.0, 0.0, 0.0, 2e-5), invalid_input);
}

TEST_CASE("B-dot detumbling estimate t = J (w0 - wf) / (eta m B)", "[actuators][detumbling]") {
  // J = 2 kg m^2, 10 deg/s -> 0.1 deg/s, 30 A m^2, 2.2e-5 T, eta = 2/pi.
  const double t = bdot_detumbling_time(2.0, 10.0 * deg, 0.1 * deg, 30.0, 2.2e-5);
  CHECK(t == Approx(2.0 * 9.9 * deg / (2.0 / pi * 30.0 * 2.2e-5)).epsilon(1e-14));
  CHECK(bdot_detumbling_time(2.0, 0.1, 0.0, 1.0, 1e-5, 1.0) == Approx(2.0 * 0.1 / 1e-5).epsilon(1e-14));
  CHECK_THROWS_AS(bdot_detumbling_time(2.0, 0.1, 0.2, 1.0, 1e-5), invalid_input);
  CHECK_THROWS_AS(bdot_detumbling_time(2.0, 0.1, 0.0, 1.0, 1e-5, 1.5), invalid_input);
}
