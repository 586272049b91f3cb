// case_settings::validate() on settings built in code (as Python and C++ users do): the same
// rules as the case loader, with "<input>" standing for the missing file position.
// (validate() lives in src/analyses/; its tests are here with the loader that shares its rules.)
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "satforge/analyses/analysis_registry.hpp"
#include "satforge/analyses/case_settings.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "case_error_of.hpp"

using namespace satforge;
using Catch::Matchers::Contains;

namespace {

/// A valid case: a 7000 km circular-ish Keplerian orbit, the default propagation and one analysis.
case_settings valid_case() {
  case_settings s;
  s.name = "code-built";
  s.orbit.semi_major_axis = 7000e3;
  s.orbit.eccentricity = 0.01;
  s.orbit.inclination = 98 * deg;
  analysis_settings propagate;
  propagate.parameters = propagate_analysis_settings{};
  s.analyses.push_back(propagate);
  return s;
}

using satforge::test::error_of;

}  // namespace

TEST_CASE("validate: a valid code-built case passes", "[io][validate]") {
  CHECK_NOTHROW(valid_case().validate());
  case_settings s = valid_case();
  s.orbit.kind = orbit_settings::form::circular;
  s.orbit.altitude = 500e3;
  CHECK_NOTHROW(s.validate());
  s.orbit.kind = orbit_settings::form::cartesian;
  s.orbit.position = {7000e3, 0, 0};
  s.orbit.velocity = {0, 7.5e3, 0};
  s.orbit.frame = frame_id::eme2000;
  CHECK_NOTHROW(s.validate());
}

TEST_CASE("validate: single values out of range", "[io][validate]") {
  case_settings s = valid_case();
  s.orbit.eccentricity = -0.1;
  CHECK(error_of(s) == "<input>: orbit.keplerian.eccentricity: value -0.1 is out of range: expected a number >= 0");
  s = valid_case();
  s.orbit.inclination = 200 * deg;
  CHECK(error_of(s) ==
        "<input>: orbit.keplerian.inclination: value 200 deg is out of range: expected an angle in [0, 180] deg");
  s = valid_case();
  s.orbit.raan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(error_of(s), Contains("orbit.keplerian.raan: value nan deg is out of range: expected a finite angle"));
  s = valid_case();
  s.orbit.gm = 0.0;
  CHECK_THAT(error_of(s), Contains("orbit.gm: value 0 m^3/s^2 is out of range: expected a gravitational parameter > 0"));
  s = valid_case();
  s.propagation.duration = -1.0;
  CHECK_THAT(error_of(s), Contains("propagation.duration: value -1 s is out of range: expected a time > 0"));
  s = valid_case();
  s.orbit.kind = orbit_settings::form::circular;
  s.orbit.altitude = -1e3;
  CHECK_THAT(error_of(s), Contains("orbit.circular.altitude: value -1 km is out of range: expected a length > 0"));
}

TEST_CASE("validate: cross-field rules", "[io][validate]") {
  case_settings s = valid_case();
  s.orbit.eccentricity = 1.0;
  CHECK_THAT(error_of(s), Contains("use cartesian for a parabolic orbit"));
  s.orbit.eccentricity = 0.5;
  s.orbit.semi_major_axis = -7000e3;
  CHECK_THAT(error_of(s), Contains("orbit.keplerian.semi_major_axis: value -7000 km does not fit eccentricity 0.5"));
  s.orbit.eccentricity = 2.0;  // asymptotes at acos(-1/2) = 120 deg
  s.orbit.anomaly = 119 * deg;
  CHECK_NOTHROW(s.validate());
  s.orbit.anomaly = 121 * deg;
  CHECK_THAT(error_of(s), Contains("expected |true_anomaly| < acos(-1/e) = 120 deg"));
  s.orbit.anomaly_is_mean = true;  // a hyperbolic mean anomaly has no limit
  CHECK_NOTHROW(s.validate());

  s = valid_case();
  s.propagation.duration = 3600;
  s.propagation.step = 7200;
  CHECK(error_of(s) == "<input>: propagation.step: value 7200 s is longer than propagation.duration (3600 s): "
                       "expected a step <= duration");
  s.propagation.duration = 2e6;
  s.propagation.step = 1.0;
  CHECK_THAT(error_of(s), Contains("value 1 s gives 2000000 output steps over 2000000 s"));
  s.propagation.step = 2.0;  // exactly 1e6 steps is allowed
  CHECK_NOTHROW(s.validate());
}

TEST_CASE("validate: names, lists and frames", "[io][validate]") {
  case_settings s = valid_case();
  s.name.clear();
  CHECK(error_of(s) == "<input>: name: value '' is empty: expected a case name");
  s = valid_case();
  // An unknown name cannot be set (an enum): the one name table names it where it is parsed.
  CHECK_THROWS_WITH(propagator_kind_names.parse("sgp8", "propagation.propagator"),
                    "propagation.propagator: value 'sgp8' is not a known propagator (did you mean 'sgp4'?): expected "
                    "one of kepler, numerical, j2_secular, sgp4");
  s.propagation.propagator = propagator_kind::sgp4;  // needs orbit.tle
  CHECK_THAT(error_of(s), Contains("propagation.propagator: value 'sgp4' needs mean elements, but the orbit is given as orbit."));
  s = valid_case();
  s.analyses.clear();
  CHECK_THAT(error_of(s), Contains("analyses: value [] is empty"));
  s = valid_case();
  // An analysis's name is that of its settings type (the registry): an unknown name cannot be
  // built in code, only written in a case file (the loader tests), and every name maps back.
  CHECK_FALSE(analysis_index("torques").has_value());
  for (std::size_t i = 0; i < analysis_count; ++i) {
    CHECK(analysis_name(default_analysis_parameters(i)) == analysis_table()[i].name);
    CHECK(analysis_index(analysis_table()[i].name) == i);
  }
  s = valid_case();
  std::get<propagate_analysis_settings>(s.analyses[0].parameters).frames = {frame_id::gcrf, frame_id::itrf, frame_id::gcrf};
  CHECK_THAT(error_of(s), Contains("analyses[0].propagate.frames[2]: value gcrf repeats frames[0]"));
  std::get<propagate_analysis_settings>(s.analyses[0].parameters).frames.clear();
  CHECK_THAT(error_of(s), Contains("analyses[0].propagate.frames: value [] is empty"));
  s = valid_case();
  CHECK_THROWS_WITH(report_format_names.parse("pdf", "output.formats[1]"),
                    "output.formats[1]: value 'pdf' is not a report format: expected one of text, markdown, json, csv");
  s.output.formats = {report_format::csv, report_format::csv};
  CHECK_THAT(error_of(s), Contains("output.formats[1]: value 'csv' is listed twice"));
  s = valid_case();
  s.orbit.kind = orbit_settings::form::cartesian;
  s.orbit.position = {7000e3, 0, 0};
  s.orbit.velocity = {0, 7.5e3, 0};
  s.orbit.frame = frame_id::teme;
  CHECK_THAT(error_of(s), Contains("orbit.cartesian.frame: value teme is not supported for an initial state yet: "
                                   "expected gcrf or eme2000"));
}

TEST_CASE("validate: locations from the settings", "[io][validate]") {
  case_settings s = valid_case();
  s.file = "cases/demo.yaml";
  s.orbit.where = {"cases/demo.yaml", 4, 3, "orbit.keplerian"};
  s.orbit.eccentricity = 1.0;
  CHECK_THAT(error_of(s), Catch::Matchers::StartsWith("cases/demo.yaml:4:3: orbit.keplerian.eccentricity: value 1 "));
  s = valid_case();
  s.file = "cases/demo.yaml";
  s.output.formats.clear();
  CHECK_THAT(error_of(s), Catch::Matchers::StartsWith("cases/demo.yaml: output.formats: value [] is empty"));
}

// ---- the numerical propagator: spacecraft, forces and its propagation options ----

namespace {

/// valid_case() with the numerical propagator.
case_settings numerical_case() {
  case_settings s = valid_case();
  s.propagation.propagator = propagator_kind::numerical;
  return s;
}

}  // namespace

TEST_CASE("validate: a valid numerical case passes", "[io][validate][numerical]") {
  case_settings s = numerical_case();
  CHECK_NOTHROW(s.validate());
  s.forces.gravity = {gravity_model_kind::jgm3, 70, 70};
  s.forces.drag.enabled = true;
  s.environment.atmosphere.model = atmosphere_kind::simple_exponential;
  s.environment.atmosphere.rho0 = 3.614e-13;
  s.environment.atmosphere.h0 = 700e3;
  s.environment.atmosphere.scale_height = 88667.0;
  s.forces.srp = {true, shadow_model::none, false};
  s.forces.third_bodies = {third_body_id::moon, third_body_id::sun};
  s.forces.relativity = true;
  s.spacecraft = {5.0, 0.0, 0.0, 0.0, 2.0};  // the limits: areas and Cd >= 0, Cr <= 2
  s.propagation.equations = equations_form::cowell;
  s.propagation.position_tolerance = 1e3;  // the largest allowed
  CHECK_NOTHROW(s.validate());
  s.forces.gravity = {gravity_model_kind::point_mass, 5, 9};  // degree and order unused for GM only
  CHECK_NOTHROW(s.validate());
}

TEST_CASE("validate: numerical values out of range", "[io][validate][numerical]") {
  case_settings s = numerical_case();
  s.spacecraft.reflectivity_coefficient = 2.5;
  CHECK(error_of(s) == "<input>: spacecraft.reflectivity_coefficient: value 2.5 is out of range: expected a number in "
                       "[0, 2] (1 absorbing, 2 specular mirror), e.g. 1.3");
  s = numerical_case();
  s.spacecraft.mass = 0.0;
  CHECK_THAT(error_of(s), Contains("spacecraft.mass: value 0 kg is out of range: expected a mass > 0"));
  s = numerical_case();
  s.spacecraft.drag_area = -1.0;
  CHECK_THAT(error_of(s), Contains("spacecraft.drag_area: value -1 m^2 is out of range: expected an area >= 0"));
  s = numerical_case();
  s.propagation.position_tolerance = 0.0;
  CHECK(error_of(s) == "<input>: propagation.position_tolerance: value 0 m is out of range: expected a length > 0 and "
                       "<= 1000 m, e.g. 1e-5 m");
  s.propagation.position_tolerance = -1e-5;
  CHECK_THAT(error_of(s), Contains("propagation.position_tolerance: value -1e-05 m is out of range"));
  s = numerical_case();
  s.forces.drag.enabled = true;
  s.environment.atmosphere.model = atmosphere_kind::simple_exponential;  // rho0 left out
  s.environment.atmosphere.h0 = 700e3;
  s.environment.atmosphere.scale_height = 88667.0;
  CHECK(error_of(s) == "<input>: environment.rho0: value 0 kg/m^3 is out of range: expected a density > 0, e.g. "
                       "3.614e-13 kg/m^3");
  s.environment.atmosphere = {};
  s.environment.atmosphere.rho0 = 3.614e-13;
  CHECK_THAT(error_of(s), Contains("environment.rho0: value 3.614e-13 kg/m^3 is given for atmosphere exponential"));
}

TEST_CASE("validate: force names and gravity degree and order", "[io][validate][numerical]") {
  case_settings s = numerical_case();
  CHECK_THROWS_WITH(gravity_model_names.parse("egm2008", "forces.gravity.model"),
                    "forces.gravity.model: value 'egm2008' is not a known gravity model: expected one of point_mass, "
                    "zonal, egm96, jgm3, file");
  s.forces.gravity = {gravity_model_kind::zonal, 7, 0};
  // One degree message for case files and code (the loader's): the expected text names the model.
  CHECK(error_of(s) == "<input>: forces.gravity.degree: value 7 is out of range: expected an integer "
                       "in [2, 6] for model zonal");
  s.forces.gravity = {gravity_model_kind::egm96, 121, 0};
  CHECK_THAT(error_of(s), Contains("value 121 is out of range: expected an integer in [2, 120] for model egm96"));
  s.forces.gravity = {gravity_model_kind::egm96, 8, 9};
  CHECK(error_of(s) == "<input>: forces.gravity.order: value 9 is greater than the degree (8): expected an integer in "
                       "[0, 8] (0 <= order <= degree)");
  s.forces.gravity = {gravity_model_kind::zonal, 4, 1};
  CHECK_THAT(error_of(s), Contains("forces.gravity.order: value 1 is out of range: expected 0 for model zonal"));
  s = numerical_case();
  CHECK_THROWS_WITH(atmosphere_kind_names.parse("jacchia71", "environment.atmosphere"),
                    Contains("environment.atmosphere: value 'jacchia71' is not a known atmosphere: expected one of "
                             "exponential, simple_exponential, us1976, harris_priester"));
  s = numerical_case();
  CHECK_THROWS_WITH(shadow_model_names.parse("penumbra", "forces.srp.shadow"),
                    Contains("forces.srp.shadow: value 'penumbra' is not a known shadow model"));
  s = numerical_case();
  s.forces.third_bodies = {third_body_id::sun, third_body_id::moon, third_body_id::sun};
  CHECK(error_of(s) == "<input>: forces.third_body[2]: value 'sun' repeats third_body[0]: expected each body at most "
                       "once");
  CHECK_THROWS_WITH(third_body_names.parse("jupiter", "forces.third_body[0]"),
                    Contains("forces.third_body[0]: value 'jupiter' is not a third body: expected one of sun, moon"));
  CHECK_THROWS_WITH(equations_form_names.parse("gauss", "propagation.equations"),
                    "propagation.equations: value 'gauss' is not a known form of the equations of motion: expected "
                    "one of equinoctial, cowell, encke");
  s = numerical_case();
  s.propagation.eop = {eop_source::file, ""};
  CHECK_THAT(error_of(s), Contains("propagation.eop: value '' is empty"));
}

TEST_CASE("validate: numerical settings with another propagator", "[io][validate][numerical]") {
  // Settings built in code cannot say whether a section was given: anything but the defaults is.
  case_settings s = valid_case();  // kepler
  s.forces.drag.enabled = true;
  CHECK(error_of(s) == "<input>: forces: forces are used only by propagator: numerical, but propagation.propagator is "
                       "kepler: expected propagation.propagator: numerical (or the default forces)");
  s = valid_case();
  s.forces.third_bodies = {third_body_id::sun};
  s.propagation.propagator = propagator_kind::j2_secular;
  CHECK_THAT(error_of(s), Contains("forces: forces are used only by propagator: numerical, but propagation.propagator "
                                   "is j2_secular"));
  s = valid_case();
  s.spacecraft.mass = 55.0;
  CHECK_THAT(error_of(s), Contains("spacecraft: spacecraft properties are used only by propagator: numerical"));
  s = valid_case();
  s.propagation.equations = equations_form::cowell;
  CHECK(error_of(s) == "<input>: propagation.equations: value 'cowell' is used only by propagator: numerical, but "
                       "propagation.propagator is kepler: expected propagation.propagator: numerical (or the default "
                       "equinoctial)");
  s = valid_case();
  s.propagation.position_tolerance = 1e-3;
  CHECK_THAT(error_of(s), Contains("propagation.position_tolerance: value 0.001 m is used only by propagator: numerical"));
  s = valid_case();
  s.propagation.eop = {eop_source::none, {}};  // EOP serve every propagator (ITRF output, geodetic coordinates)
  CHECK_NOTHROW(s.validate());
}

TEST_CASE("validate: j2_secular needs an ellipse", "[io][validate][numerical]") {
  case_settings s = valid_case();
  s.propagation.propagator = propagator_kind::j2_secular;
  CHECK_NOTHROW(s.validate());
  s.orbit.eccentricity = 1.5;
  s.orbit.semi_major_axis = -20000e3;
  CHECK(error_of(s) == "<input>: orbit.keplerian.eccentricity: value 1.5 is not the eccentricity of an ellipse: "
                       "expected e < 1 for propagator: j2_secular (kepler or numerical for e >= 1)");
  // Cartesian: v = 11 km/s at 7000 km is above escape speed (sqrt(2 GM / r) = 10.67 km/s), so e > 1.
  s = valid_case();
  s.propagation.propagator = propagator_kind::j2_secular;
  s.orbit.kind = orbit_settings::form::cartesian;
  s.orbit.position = {7000e3, 0, 0};
  s.orbit.velocity = {0, 11e3, 0};
  CHECK_THAT(error_of(s), Contains("orbit.cartesian: value with eccentricity 1.1"));
  s.orbit.velocity = {0, 7.5e3, 0};
  CHECK_NOTHROW(s.validate());
}
