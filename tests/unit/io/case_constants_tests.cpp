// The case loader and validate() for the model constants of issue 11 item 7: forces.srp
// {solar_pressure | solar_irradiance, earth_radius} and forces.ephemeris (de421 | analytic |
// {file: ...}); each default noted when not given; errors name file:line:column, key, value and
// what was expected. Expected SI values are the case files' numbers times the unit definitions
// (1 km = 1000 m; a pressure is an irradiance over c = 299792458 m/s, exact).
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "satforge/analyses/case_settings.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/io/case_loader.hpp"
#include "case_error_of.hpp"

using namespace satforge;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using satforge::test::error_of;

namespace {

/// A numerical case; `forces` is the forces section from line 6.
std::string numerical_case(const std::string& forces, const std::string& analyses = "analyses: [propagate]\n") {
  return "name: test\nepoch: 2005-01-01T00:00:00Z\norbit:\n"
         "  keplerian: {semi_major_axis: 7000 km, eccentricity: 0.01, inclination: 98 deg}\n"
         "propagation: {propagator: numerical}\n" +
         forces + analyses;
}

bool noted(const case_settings& s, const std::string& line) {
  return std::count(s.defaults_applied.begin(), s.defaults_applied.end(), line) == 1;
}

}  // namespace

TEST_CASE("case loader: forces.srp solar_pressure and earth_radius, given and defaulted", "[io][case][constants]") {
  case_settings s = load_case_text(numerical_case("forces: {srp: {solar_pressure: 4.56e-6 N/m^2, earth_radius: 6378.137 km}}\n"),
                                   "x.yaml");
  CHECK(s.forces.srp.enabled);
  CHECK(s.forces.srp.solar_pressure == 4.56e-6);
  CHECK(s.forces.srp.earth_radius == 6378137.0);
  for (const std::string& d : s.defaults_applied) CHECK_THAT(d, !StartsWith("forces.srp.solar") && !StartsWith("forces.srp.earth"));
  // Plain numbers: N/m^2 and km; an irradiance instead, over c.
  s = load_case_text(numerical_case("forces: {srp: {solar_pressure: 4.5e-6, earth_radius: 6378}}\n"), "x.yaml");
  CHECK(s.forces.srp.solar_pressure == 4.5e-6);
  CHECK(s.forces.srp.earth_radius == 6378e3);
  s = load_case_text(numerical_case("forces: {srp: {solar_irradiance: 1367 W/m^2}}\n"), "x.yaml");
  CHECK(s.forces.srp.solar_pressure == 1367.0 / constants::speed_of_light);
  s = load_case_text(numerical_case("forces: {srp: {solar_irradiance: 0.1361 W/cm^2}}\n"), "x.yaml");
  CHECK(s.forces.srp.solar_pressure == Approx(1361.0 / constants::speed_of_light).epsilon(1e-15));
  // srp: true: both defaults noted, the pressure with where it comes from.
  s = load_case_text(numerical_case("forces: {srp: true}\n"), "x.yaml");
  CHECK(s.forces.srp.solar_pressure == constants::solar_pressure_1au);
  CHECK(s.forces.srp.earth_radius == constants::earth_radius);
  CHECK(noted(s, "forces.srp.solar_pressure = 4.53980733564685e-06 N/m^2 (1361 W/m^2 / c) (default)"));
  CHECK(noted(s, "forces.srp.earth_radius = 6378.1363 km (default)"));
  CHECK_NOTHROW(s.validate());
  // SRP off: its constants are not used, and not noted.
  s = load_case_text(numerical_case("forces: {srp: false}\n"), "x.yaml");
  for (const std::string& d : s.defaults_applied) CHECK_THAT(d, !StartsWith("forces.srp.solar") && !StartsWith("forces.srp.earth"));
}

TEST_CASE("case loader errors: forces.srp constants", "[io][case][constants][errors]") {
  CHECK(error_of(numerical_case("forces: {srp: {solar_pressure: 4.56e-6 N/m^2, solar_irradiance: 1367 W/m^2}}\n")) ==
        "x.yaml:6:65: forces.srp.solar_irradiance: value '1367 W/m^2' is given with solar_pressure (at x.yaml:6:32): "
        "expected either solar_pressure [N/m^2] or solar_irradiance [W/m^2] (the pressure is the irradiance / c)");
  CHECK_THAT(error_of(numerical_case("forces: {srp: {solar_pressure: 1361 W/m^2}}\n")),
             StartsWith("x.yaml:6:32: forces.srp.solar_pressure: value '1361 W/m^2' is an irradiance: expected a pressure"));
  CHECK_THAT(error_of(numerical_case("forces: {srp: {solar_pressure: 0.01 N/m^2}}\n")),
             StartsWith("x.yaml:6:32: forces.srp.solar_pressure: value '0.01 N/m^2' is out of range: expected a pressure in "
                        "[0, 1e-3] N/m^2"));
  // A radius in metres written as a plain number (km) is caught by the range.
  CHECK_THAT(error_of(numerical_case("forces: {srp: {earth_radius: 6378137}}\n")),
             StartsWith("x.yaml:6:30: forces.srp.earth_radius: value '6378137' is out of range: expected a radius in "
                        "[6000, 7000] km, e.g. 6378.137 km"));
  CHECK_THAT(error_of(numerical_case("forces: {srp: {earth_radus: 6378.137 km}}\n")),
             Contains("unknown key 'earth_radus' (did you mean 'earth_radius'?)"));
  // validate() checks settings built in code the same way.
  case_settings s = load_case_text(numerical_case("forces: {srp: true}\n"), "x.yaml");
  s.forces.srp.earth_radius = 6378137e3;
  CHECK_THROWS_WITH(s.validate(), Contains("forces.srp.earth_radius: value 6378137 km is out of range"));
  s.forces.srp.earth_radius = constants::wgs84_a;
  s.forces.srp.solar_pressure = -1.0;
  CHECK_THROWS_WITH(s.validate(), Contains("forces.srp.solar_pressure: value -1 N/m^2 is out of range"));
}

TEST_CASE("case loader: forces.ephemeris", "[io][case][constants][ephemeris]") {
  case_settings s = load_case_text(numerical_case("forces: {third_body: [sun]}\n"), "cases/x.yaml");
  CHECK(s.forces.ephemeris.source == ephemeris_source::de421);
  CHECK(noted(s, "forces.ephemeris = de421 (default)"));
  CHECK(s.forces.ephemeris.where.file == "cases/x.yaml");  // run-time errors name the case
  s = load_case_text(numerical_case("forces: {third_body: [sun], ephemeris: analytic}\n"), "cases/x.yaml");
  CHECK(s.forces.ephemeris.source == ephemeris_source::analytic);
  s = load_case_text(numerical_case("forces:\n  third_body: [sun]\n  ephemeris: {file: eph/de440_2000_2030.bsp}\n"),
                     "cases/x.yaml");
  CHECK(s.forces.ephemeris.source == ephemeris_source::file);
  CHECK(s.forces.ephemeris.file == "cases/eph/de440_2000_2030.bsp");  // relative to the case file's folder
  CHECK(s.forces.ephemeris.where.describe() == "cases/x.yaml:8:21");
  CHECK_NOTHROW(s.validate());
  s = load_case_text(numerical_case("forces: {ephemeris: {file: /data/de440.bsp}}\n"), "cases/x.yaml");
  CHECK(s.forces.ephemeris.file == "/data/de440.bsp");
  for (const std::string& d : s.defaults_applied) CHECK_THAT(d, !StartsWith("forces.ephemeris"));
  // A kepler case has no forces, and notes no ephemeris.
  s = load_case_text("name: t\nepoch: 2005-01-01T00:00:00Z\norbit: {circular: {altitude: 500 km, inclination: 51.6 deg}}\n"
                     "analyses: [propagate]\n",
                     "x.yaml");
  for (const std::string& d : s.defaults_applied) CHECK_THAT(d, !StartsWith("forces."));
}

TEST_CASE("case loader errors: forces.ephemeris", "[io][case][constants][ephemeris][errors]") {
  CHECK(error_of(numerical_case("forces: {ephemeris: de440}\n")) ==
        "x.yaml:6:21: forces.ephemeris: value 'de440' is not a known ephemeris (did you mean 'de421'?): expected "
        "de421 (the shipped DE421 extract, 2000-2050), analytic, or {file: <path>} (a JPL SPK file in the shipped "
        "format, e.g. a DE440 extract)");
  CHECK_THAT(error_of(numerical_case("forces: {ephemeris: {path: x.bsp}}\n")),
             StartsWith("x.yaml:6:22: forces.ephemeris.path: unknown key 'path'"));
  CHECK_THAT(error_of(numerical_case("forces: {ephemeris: {}}\n")), Contains("missing required key 'file'"));
  CHECK_THAT(error_of(numerical_case("forces: {ephemeris: {file: ''}}\n")), StartsWith("x.yaml:6:28: forces.ephemeris.file"));
  // validate(): a file source without a path, built in code.
  case_settings s = load_case_text(numerical_case(""), "x.yaml");
  s.forces.ephemeris.source = ephemeris_source::file;
  CHECK_THROWS_WITH(s.validate(), StartsWith("x.yaml: forces.ephemeris.file: value '' is empty"));
  // Forces (and so an ephemeris) only with the numerical propagator.
  s.forces.ephemeris = ephemeris_from_text("analytic");
  s.propagation.propagator = propagator_kind::kepler;
  CHECK_THROWS_WITH(s.validate(), Contains("forces: forces are used only by propagator: numerical"));
}

TEST_CASE("case loader: the torque analysis's solar_pressure defaults to forces.srp.solar_pressure", "[io][case][constants]") {
  const std::string spacecraft = "spacecraft: {mass: 55 kg, body: {box: [46.8 cm, 46.8 cm, 68.0 cm]}}\n";
  case_settings s = load_case_text(numerical_case(spacecraft + "forces: {srp: {solar_pressure: 4.56e-6 N/m^2}}\n",
                                                  "analyses: [disturbance_torques]\n"),
                                   "x.yaml");
  CHECK(std::get<disturbance_torques_settings>(s.analyses.at(0).parameters).solar_pressure == 4.56e-6);
  CHECK(noted(s, "analyses[0].disturbance_torques.solar_pressure = 4.56e-06 N/m^2 (default)"));
  s = load_case_text(numerical_case(spacecraft + "forces: {srp: {solar_pressure: 4.56e-6 N/m^2}}\n",
                                    "analyses: [{disturbance_torques: {solar_pressure: 4.5e-6 N/m^2}}]\n"),
                     "x.yaml");
  CHECK(std::get<disturbance_torques_settings>(s.analyses.at(0).parameters).solar_pressure == 4.5e-6);
  // Without forces: the same constant as the force model's default.
  CHECK(disturbance_torques_settings{}.solar_pressure == srp_settings{}.solar_pressure);
}
