// The case loader: valid cases in SI, the defaults it records, and one test per error class
// with the message it gives (file:line:column, dotted key, value as written, what was expected).
// Expected SI values are the case files' numbers times the unit definitions.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/io/case_loader.hpp"
#include "case_error_of.hpp"
#include "readme_example.hpp"

using namespace satforge;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const std::string data_dir = std::string(SATFORGE_TEST_DATA_DIR) + "/cases/";

using satforge::test::error_of;
using satforge::test::readme_example;

/// A valid case around an orbit block (lines 1-3 are name, epoch, "orbit:"; the block starts on line 4).
std::string with_orbit(const std::string& orbit_block, const std::string& tail = "analyses: [propagate]\n") {
  return "name: test\nepoch: 2005-01-01T00:00:00Z\norbit:\n" + orbit_block + tail;
}

const std::string good_keplerian =
    "  keplerian: {semi_major_axis: 7000 km, eccentricity: 0.01, inclination: 98 deg}\n";

/// A valid case with the numerical propagator: lines 1-4 as with_orbit(good_keplerian), line 5
/// "propagation: {propagator: numerical}", then `sections` from line 6.
std::string numerical_case(const std::string& sections) {
  return with_orbit(good_keplerian, "propagation: {propagator: numerical}\n" + sections + "analyses: [propagate]\n");
}

}  // namespace

TEST_CASE("case loader: a complete Keplerian case in SI", "[io][case]") {
  const case_settings s = load_case_file(data_dir + "two_body.yaml");
  CHECK(s.name == "Two-body demonstration");
  CHECK(s.description == "Sun-synchronous-like orbit, two-body motion for one day");
  CHECK(s.file == data_dir + "two_body.yaml");
  CHECK(s.start == epoch::parse("2005-01-01T00:00:00Z"));
  const orbit_settings& o = s.orbit;
  CHECK(o.kind == orbit_settings::form::keplerian);
  CHECK(o.semi_major_axis == Approx(6878137.0).epsilon(1e-15));
  CHECK(o.eccentricity == 0.001);
  CHECK(o.inclination == Approx(97.4 * pi / 180).epsilon(1e-15));
  CHECK(o.raan == Approx(30 * pi / 180).epsilon(1e-15));
  CHECK(o.argument_of_periapsis == Approx(pi / 2).epsilon(1e-15));
  CHECK(o.anomaly == 0.5);
  CHECK_FALSE(o.anomaly_is_mean);
  CHECK(o.gm == 3.986004415e14);
  CHECK(o.where.file == s.file);
  CHECK(o.where.line == 6);  // the line of 'keplerian:'
  CHECK(o.where.column == 3);
  CHECK(o.where.key == "orbit.keplerian");
  CHECK(s.propagation.propagator == propagator_kind::kepler);
  CHECK(s.propagation.duration == 86400.0);
  CHECK(s.propagation.step == 600.0);
  CHECK(s.propagation.where.line == 14);
  CHECK(s.propagation.eop.source == eop_source::shipped);
  REQUIRE(s.analyses.size() == 1);
  CHECK(s.analyses[0].type() == "propagate");
  CHECK(s.analyses[0].where.line == 20);
  CHECK(s.analyses[0].where.key == "analyses[0]");
  const auto& p = std::get<propagate_analysis_settings>(s.analyses[0].parameters);
  CHECK(p.frames == std::vector<frame_id>{frame_id::gcrf, frame_id::itrf});
  CHECK(p.geodetic);
  CHECK_FALSE(p.elements);
  CHECK(s.output.formats == std::vector{report_format::text, report_format::markdown, report_format::json, report_format::csv});
  CHECK(s.defaults_applied.empty());
}

TEST_CASE("case loader: a minimal circular case records every default", "[io][case]") {
  const case_settings s = load_case_file(data_dir + "circular_minimal.yaml");
  CHECK(s.orbit.kind == orbit_settings::form::circular);
  CHECK(s.orbit.altitude == 500e3);  // plain number: km
  CHECK(s.orbit.inclination == Approx(51.6 * pi / 180).epsilon(1e-15));  // plain number: deg
  CHECK(s.orbit.raan == 0.0);
  CHECK(s.orbit.argument_of_latitude == 0.0);
  CHECK(s.orbit.gm == constants::earth_gm);
  CHECK(s.propagation.duration == 86400.0);
  CHECK(s.propagation.step == 600.0);
  CHECK(s.output.formats == std::vector{report_format::text, report_format::json, report_format::csv});
  CHECK(s.defaults_applied == std::vector<std::string>{
                                  "orbit.circular.raan = 0 deg (default)",
                                  "orbit.circular.argument_of_latitude = 0 deg (default)",
                                  "orbit.gm = 3.986004415e+14 m^3/s^2 (default)",
                                  "propagation.propagator = kepler (default)",
                                  "propagation.duration = 86400 s (default)",
                                  "propagation.step = 600 s (default)",
                                  "propagation.eop = default (default)",
                                  "analyses[0].propagate.frames = [gcrf] (default)",
                                  "analyses[0].propagate.geodetic = true (default)",
                                  "analyses[0].propagate.elements = true (default)",
                                  "output.formats = [text, json, csv] (default)",
                              });
}

TEST_CASE("case loader: Cartesian vectors with per-component units", "[io][case]") {
  const case_settings s = load_case_file(data_dir + "cartesian_mixed_units.yaml");
  CHECK(s.orbit.kind == orbit_settings::form::cartesian);
  CHECK(s.orbit.position.x() == Approx(6878137.0).epsilon(1e-15));
  CHECK(s.orbit.position.y() == 0.0);
  CHECK(s.orbit.velocity.y() == 7612.608);
  CHECK(s.orbit.velocity.z() == 1.0);  // 0.001 km/s
  CHECK(s.orbit.frame == frame_id::eme2000);  // "J2000" is parse_frame_id's alias
  CHECK(s.start == epoch::parse("2005-01-01T00:00:00 TT"));
  CHECK(s.propagation.duration == 5400.0);
  CHECK(s.propagation.step == 60.0);  // plain number: s
  CHECK(s.output.formats == std::vector{report_format::json});
  // `- propagate:` with an empty value takes every parameter's default.
  CHECK(std::get<propagate_analysis_settings>(s.analyses.at(0).parameters).frames == std::vector<frame_id>{frame_id::gcrf});
}

TEST_CASE("case loader: mean anomaly and hyperbolic orbits", "[io][case]") {
  const case_settings s = load_case_text(
      with_orbit("  keplerian: {semi_major_axis: -20000, eccentricity: 1.5, inclination: 10, mean_anomaly: 2 rad}\n"),
      "h.yaml");
  CHECK(s.orbit.anomaly_is_mean);
  CHECK(s.orbit.anomaly == 2.0);
  CHECK(s.orbit.semi_major_axis == -20000e3);
}

TEST_CASE("case loader errors: out-of-range value, from a file", "[io][case][errors]") {
  // The loader reads, validate() checks (as run_case and `satforge validate` do), at the value's position.
  CHECK_THROWS_WITH(load_case_file(data_dir + "bad_eccentricity.yaml").validate(),
                    data_dir + "bad_eccentricity.yaml:7:19: orbit.keplerian.eccentricity: value '-0.1' is out of "
                               "range: expected a number >= 0");
  CHECK(error_of(with_orbit("  circular: {altitude: 500 km, inclination: 200 deg}\n")) ==
        "x.yaml:4:45: orbit.circular.inclination: value '200 deg' is out of range: expected an angle in [0, 180] deg");
  CHECK_THAT(error_of(with_orbit("  circular: {altitude: -5 km, inclination: 20 deg}\n")),
             StartsWith("x.yaml:4:24: orbit.circular.altitude: value '-5 km' is out of range: expected a length > 0"));
  CHECK_THAT(error_of(with_orbit(good_keplerian, "propagation: {step: 0 s}\nanalyses: [propagate]\n")),
             StartsWith("x.yaml:5:21: propagation.step: value '0 s' is out of range: expected a time > 0"));
}

TEST_CASE("case loader: the location map, read once and check once", "[io][case][locations]") {
  // Line 4 is "  circular: {altitude: 500 km, inclination: 200 deg}": inclination's value starts at
  // column 45 (counted by hand), the key path as the loader writes it.
  const case_settings s = load_case_text(with_orbit("  circular: {altitude: 500 km, inclination: 200 deg}\n"), "x.yaml");
  // The loader only reads: the out-of-range inclination is in the settings, SI (200 deg in rad).
  CHECK(s.orbit.inclination == Approx(200.0 * satforge::deg));
  const input_locations::entry* at = s.locations.find("orbit.circular.inclination");
  REQUIRE(at != nullptr);
  CHECK(at->where.describe() == "x.yaml:4:45");
  CHECK(at->written == "200 deg");
  CHECK(s.locations.has("analyses[0]"));
  CHECK_FALSE(s.locations.has("propagation.step"));  // not in the file: validate() names the section
  // validate() is the one check, and names the recorded position and text.
  CHECK_THROWS_WITH(s.validate(), "x.yaml:4:45: orbit.circular.inclination: value '200 deg' is out of range: expected "
                                  "an angle in [0, 180] deg");
  // The same settings built in code have no locations: the value in the display unit, no position.
  case_settings code = s;
  code.locations = input_locations{};
  code.orbit.where = input_location{};
  CHECK_THROWS_WITH(code.validate(), "<input>: orbit.circular.inclination: value 200 deg is out of range: expected an "
                                     "angle in [0, 180] deg");
  // Settings changed after loading (as Python or C++ may): the file's text no longer stands for
  // the value, so the message names the section (orbit.circular at 4:3) and the value itself.
  case_settings edited = s;
  edited.orbit.inclination = 190.0 * satforge::deg;
  CHECK_THROWS_WITH(edited.validate(), "x.yaml:4:13: orbit.circular.inclination: value 190 deg is out of range: "
                                       "expected an angle in [0, 180] deg");
}

TEST_CASE("case errors moved from the reader to validate() keep the reader's messages", "[io][case][locations][errors]") {
  // Each expected message is the one the reader gave when it checked these values itself (satforge
  // before read once, check once); line:column counted in the YAML texts below.
  const std::string head = "name: t\nepoch: 2005-01-01T00:00:00Z\norbit:\n  circular: {altitude: 500 km, inclination: 98 deg}\n";
  // Lines 5-11: a spacecraft with a body, one panel and one component (line 9 the panel, 11 the component).
  const auto torque_case = [&](const std::string& panel_area, const std::string& component_mass,
                               const std::string& analyses) {
    return head + "spacecraft:\n  mass: 10 kg\n  body: {box: [20 cm, 20 cm, 30 cm]}\n  panels:\n    - {area: " + panel_area +
           ", normal: [1, 0, 0], centre: [0, 0, 0]}\n  components:\n    - {name: bus, kind: solid_box, mass: " +
           component_mass + ", box: [20 cm, 20 cm, 30 cm], corner: [0 cm, 0 cm, 0 cm]}\nanalyses:\n" + analyses;
  };
  CHECK(error_of(torque_case("1 m^2", "10 kg", "  - disturbance_torques\n  - actuator_sizing: {final_rate: 20 deg/s}\n")) ==
        "x.yaml:14:35: analyses[1].actuator_sizing.final_rate: value '20 deg/s' is above initial_rate 10 deg/s: "
        "expected a final rate <= initial_rate");
  CHECK(error_of(torque_case("1 m^2", "10 kg", "  - disturbance_torques: {mode: time_history, orbits: 0.5}\n")) ==
        "x.yaml:13:55: analyses[0].disturbance_torques.orbits: value '0.5' is less than one orbit: expected at least 1 "
        "orbit for mode time_history (the statistics are over whole orbits)");
  CHECK(error_of(torque_case("-1 m^2", "10 kg", "  - disturbance_torques\n")) ==
        "x.yaml:9:14: spacecraft.panels[0].area: value '-1 m^2' is out of range: expected an area >= 0, e.g. 1 m^2");
  CHECK(error_of(torque_case("1 m^2", "-10 kg", "  - disturbance_torques\n")) ==
        "x.yaml:11:42: spacecraft.components[0].mass: value '-10 kg' is out of range: expected a mass >= 0, e.g. 5.9 kg");
  CHECK(error_of(head + "analyses:\n  - design_rgt: {min_altitude: 600 km, max_altitude: 400 km}\n") ==
        "x.yaml:6:54: analyses[0].design_rgt.max_altitude: value '400 km' is below min_altitude: expected a length >= "
        "min_altitude (600 km)");
  CHECK(error_of(head + "analyses:\n  - debris: {year: 1980}\n") ==
        "x.yaml:6:20: analyses[0].debris.year: value '1980' is out of range: expected a year in [1988, 2100] (NASA-91 "
        "growth laws start in 1988)");
  CHECK_THAT(error_of(head + "analyses:\n  - design_walker: {pattern: '56:24/5/1', altitude: 23222 km}\n"),
             StartsWith("x.yaml:6:30: analyses[0].design_walker.pattern: value '56:24/5/1' is not a valid pattern ("));
  CHECK(error_of(head + "propagation: {propagator: numerical}\nforces: {srp: {solar_irradiance: 1e9 W/m^2}}\n"
                        "analyses: [propagate]\n") ==
        "x.yaml:6:34: forces.srp.solar_irradiance: value '1e9 W/m^2' is out of range: expected an irradiance in [0, "
        "299792.458] W/m^2 (at 1 au), e.g. 1361 W/m^2");
}

TEST_CASE("case loader errors: unknown keys with a suggestion", "[io][case][errors]") {
  CHECK(error_of(with_orbit("  keplerian:\n    semi_major_axis: 7000\n    eccentrcity: 0.1\n    inclination: 98\n")) ==
        "x.yaml:6:5: orbit.keplerian.eccentrcity: unknown key 'eccentrcity' (did you mean 'eccentricity'?): expected "
        "one of semi_major_axis, eccentricity, inclination, raan, argument_of_periapsis, true_anomaly, mean_anomaly");
  CHECK_THAT(error_of("Name: test\n"), StartsWith("x.yaml:1:1: Name: unknown key 'Name' (did you mean 'name'?)"));
  // Far from every key: no suggestion, the list of keys.
  CHECK(error_of(with_orbit(good_keplerian, "atmosphere: {atmosphere: us1976}\nanalyses: [propagate]\n")) ==
        "x.yaml:5:1: atmosphere: unknown key 'atmosphere': expected one of name, description, epoch, orbit, "
        "spacecraft, forces, environment, propagation, analyses, output");
}

TEST_CASE("case loader errors: wrong types", "[io][case][errors]") {
  CHECK(error_of(with_orbit("  circular: {altitude: 500 km, inclination: {deg: 98}}\n")) ==
        "x.yaml:4:45: orbit.circular.inclination: value '{deg: 98}' is a map: expected an angle, e.g. 98 deg");
  CHECK(error_of(with_orbit("  keplerian: {semi_major_axis: 7000 km, eccentricity: small, inclination: 98 deg}\n")) ==
        "x.yaml:4:55: orbit.keplerian.eccentricity: value 'small' is not a number: expected a number, e.g. 0.001");
  CHECK(error_of("name: test\nepoch: 2005-01-01\norbit: circular\n") ==
        "x.yaml:3:8: orbit: value 'circular' is a text: expected a map with exactly one of keplerian, circular, "
        "cartesian or tle (and optionally gm)");
  CHECK_THAT(error_of("name: [a, b]\n"), StartsWith("x.yaml:1:7: name: value '[a, b]' is a list: expected a case name"));
  CHECK_THAT(error_of(with_orbit(good_keplerian, "analyses:\n  - propagate: {geodetic: yes}\n")),
             StartsWith("x.yaml:6:27: analyses[0].propagate.geodetic: value 'yes' is not a boolean: expected true or false"));
  CHECK_THAT(error_of(with_orbit("  cartesian: {position: [7000, 0], velocity: [0, 7.5, 0]}\n")),
             StartsWith("x.yaml:4:25: orbit.cartesian.position: value '[7000, 0]' has 2 items: expected a list of 3 "
                        "values, each a length"));
  CHECK_THAT(error_of(with_orbit("  cartesian: {position: [7000, 0, 0 kg], velocity: [0, 7.5, 0]}\n")),
             StartsWith("x.yaml:4:35: orbit.cartesian.position[2]: value '0 kg' is a mass: expected a length"));
  CHECK_THAT(error_of("name: test\nepoch:\n"), StartsWith("x.yaml:2:1: epoch: value is empty: expected an ISO 8601"));
  CHECK_THAT(error_of("- name\n"), StartsWith("x.yaml:1:1: value '[name]' is a list: expected a map of case settings"));
  CHECK_THAT(error_of(""), StartsWith("x.yaml:1:1: value is empty: expected a map of case settings"));
}

TEST_CASE("case loader errors: missing required keys", "[io][case][errors]") {
  CHECK(error_of(with_orbit("  keplerian:\n    eccentricity: 0.1\n    inclination: 98\n")) ==
        "x.yaml:4:3: orbit.keplerian: missing required key 'semi_major_axis': expected a length, e.g. 400 km");
  CHECK(error_of("epoch: 2005-01-01\n") == "x.yaml:1:1: missing required key 'name': expected a case name, e.g. "
                                           "'name: Two-body demonstration'");
  CHECK_THAT(error_of(with_orbit(good_keplerian, "")), Contains("missing required key 'analyses'"));
  CHECK_THAT(error_of(with_orbit("  gm: 3.986e14\n")),
             StartsWith("x.yaml:3:1: orbit: no orbit form is given: expected exactly one of keplerian, circular, cartesian or tle"));
}

TEST_CASE("case loader errors: bad units and dimensions", "[io][case][errors]") {
  CHECK(error_of(with_orbit("  circular: {altitude: 500 kg, inclination: 98 deg}\n")) ==
        "x.yaml:4:24: orbit.circular.altitude: value '500 kg' is a mass: expected a length, e.g. 400 km");
  CHECK(error_of(with_orbit("  circular: {altitude: 500 kms, inclination: 98 deg}\n")) ==
        "x.yaml:4:24: orbit.circular.altitude: value '500 kms' has an unknown unit 'kms' (did you mean 'km'?): "
        "expected a length, e.g. 400 km");
  CHECK_THAT(error_of(with_orbit(good_keplerian, "propagation: {duration: 1 km}\nanalyses: [propagate]\n")),
             StartsWith("x.yaml:5:25: propagation.duration: value '1 km' is a length: expected a time, e.g. 10 min"));
}

TEST_CASE("case loader errors: bad epochs", "[io][case][errors]") {
  const std::string msg = error_of("name: test\nepoch: 2005-13-01T00:00:00Z\n");
  CHECK_THAT(msg, StartsWith("x.yaml:2:8: epoch: value '2005-13-01T00:00:00Z' is not a valid epoch ("));
  CHECK_THAT(msg, Contains("expected an ISO 8601 date and time, e.g. 2005-01-01T00:00:00Z"));
}

TEST_CASE("case loader errors: more than one orbit form", "[io][case][errors]") {
  CHECK(error_of(with_orbit(good_keplerian + "  circular: {altitude: 500, inclination: 98}\n")) ==
        "x.yaml:5:13: orbit.circular: a second orbit form (orbit.keplerian is given at x.yaml:4:14): expected "
        "exactly one of keplerian, circular, cartesian or tle (and optionally gm)");
}

TEST_CASE("case loader errors: YAML syntax, duplicates, documents", "[io][case][errors]") {
  CHECK_THAT(error_of("name: [unclosed\nepoch: 2005-01-01\n"), StartsWith("x.yaml:"));
  CHECK_THAT(error_of("name: [unclosed\nepoch: 2005-01-01\n"), Contains(": YAML syntax error: "));
  CHECK_THAT(error_of("name: a\n  bad indent: b\n"), StartsWith("x.yaml:2:"));
  CHECK(error_of("name: a\nname: b\n") ==
        "x.yaml:2:1: name: key 'name' is given twice (first at x.yaml:1:7): expected each key at most once");
  CHECK_THAT(error_of("name: a\n---\nname: b\n"),
             StartsWith("x.yaml:3:1: a second YAML document starts here: expected one case per file"));
}

TEST_CASE("case loader errors: files", "[io][case][errors]") {
  CHECK_THROWS_WITH(load_case_file(data_dir + "no_such_case.yaml"),
                    data_dir + "no_such_case.yaml: case file not found: expected the path of a YAML case file");
  CHECK_THROWS_WITH(load_case_file(data_dir), Contains("is not a regular file"));
}

TEST_CASE("case loader errors: names with suggestions", "[io][case][errors]") {
  // (the list of analyses grows as layers add theirs: only its start is fixed here)
  CHECK_THAT(error_of(with_orbit(good_keplerian, "analyses: [propagte]\n")),
             Catch::StartsWith("x.yaml:5:12: analyses[0]: value 'propagte' is not a known analysis (did you mean "
                               "'propagate'?): expected one of propagate, "));
  CHECK_THAT(error_of(with_orbit(good_keplerian, "analyses:\n  - propagte: {}\n")),
             StartsWith("x.yaml:6:5: analyses[0].propagte: unknown key 'propagte' (did you mean 'propagate'?)"));
  CHECK(error_of(with_orbit(good_keplerian, "analyses: [propagate]\noutput: {formats: [text, jsn]}\n")) ==
        "x.yaml:6:26: output.formats[1]: value 'jsn' is not a report format (did you mean 'json'?): expected one of "
        "text, markdown, json, csv");
  CHECK_THAT(error_of(with_orbit(good_keplerian, "propagation: {propagator: sgp8}\nanalyses: [propagate]\n")),
             StartsWith("x.yaml:5:27: propagation.propagator: value 'sgp8' is not a known propagator (did you mean "
                        "'sgp4'?): expected one of kepler, numerical, j2_secular, sgp4"));
  // sgp4 needs a TLE orbit: the error points at the propagator's value.
  CHECK_THAT(error_of(with_orbit(good_keplerian, "propagation: {propagator: sgp4}\nanalyses: [propagate]\n")),
             StartsWith("x.yaml:5:27: propagation.propagator: value 'sgp4' needs mean elements, but the orbit is "
                        "given as orbit.keplerian: expected orbit.tle"));
  CHECK_THAT(error_of(with_orbit(good_keplerian, "analyses:\n  - propagate: {frames: [gcrf, itrff]}\n")),
             StartsWith("x.yaml:6:32: analyses[0].propagate.frames[1]: value 'itrff' is not a frame (did you mean "
                        "'itrf'?): expected one of gcrf, eme2000, itrf, teme"));
}

TEST_CASE("case loader errors: analysis items", "[io][case][errors]") {
  CHECK_THAT(error_of(with_orbit(good_keplerian, "analyses: []\n")),
             StartsWith("x.yaml:5:11: analyses: value '[]' is empty: expected a non-empty list of analyses"));
  CHECK_THAT(error_of(with_orbit(good_keplerian, "analyses:\n  - {propagate: {}, other: {}}\n")),
             StartsWith("x.yaml:6:21: analyses[0].other: unknown key 'other'"));
  CHECK_THAT(error_of(with_orbit(good_keplerian, "analyses:\n  - propagate: fast\n")),
             StartsWith("x.yaml:6:16: analyses[0].propagate: value 'fast' is a text: expected a map of parameters"));
  CHECK_THAT(error_of(with_orbit(good_keplerian, "analyses:\n  - propagate: {frames: [gcrf, gcrf]}\n")),
             StartsWith("x.yaml:6:5: analyses[0].propagate.frames[1]: value gcrf repeats frames[0]"));
}

TEST_CASE("case loader errors: orbit rules", "[io][case][errors]") {
  CHECK_THAT(error_of(with_orbit("  keplerian: {semi_major_axis: 7000, eccentricity: 1, inclination: 98}\n")),
             StartsWith("x.yaml:4:14: orbit.keplerian.eccentricity: value 1 describes a parabolic orbit"));
  CHECK_THAT(error_of(with_orbit("  keplerian: {semi_major_axis: 7000, eccentricity: 1, inclination: 98}\n")),
             Contains("use cartesian for a parabolic orbit"));
  CHECK(error_of(with_orbit("  keplerian: {semi_major_axis: 7000, eccentricity: 1.2, inclination: 98}\n")) ==
        "x.yaml:4:14: orbit.keplerian.semi_major_axis: value 7000 km does not fit eccentricity 1.2: expected a "
        "semi-major axis < 0 for a hyperbolic orbit (e > 1)");
  CHECK_THAT(error_of(with_orbit("  keplerian: {semi_major_axis: -7000, eccentricity: 0.2, inclination: 98}\n")),
             Contains("expected a semi-major axis > 0 for an elliptical orbit (e < 1)"));
  CHECK_THAT(error_of(with_orbit("  keplerian: {semi_major_axis: -7000, eccentricity: 2, inclination: 9, "
                                 "true_anomaly: 150}\n")),
             Contains("orbit.keplerian.true_anomaly: value 150 deg is beyond the asymptotes"));
  CHECK_THAT(error_of(with_orbit("  keplerian: {semi_major_axis: 7000, eccentricity: 0.1, inclination: 9, "
                                 "true_anomaly: 1, mean_anomaly: 2}\n")),
             StartsWith("x.yaml:4:104: orbit.keplerian.mean_anomaly: value '2' is given together with true_anomaly "
                        "(at x.yaml:4:87): expected either true_anomaly or mean_anomaly"));
  CHECK(error_of(with_orbit("  cartesian: {position: [7000, 0, 0], velocity: [0, 7.5, 0], frame: itrf}\n")) ==
        "x.yaml:4:69: orbit.cartesian.frame: value 'itrf' is not supported for an initial state yet: expected gcrf "
        "or eme2000");
  CHECK_THAT(error_of(with_orbit("  cartesian: {position: [0, 0, 0], velocity: [0, 7.5, 0]}\n")),
             Contains("orbit.cartesian.position: value [0, 0, 0] is the centre of the Earth"));
}

TEST_CASE("case loader errors: propagation grid", "[io][case][errors]") {
  CHECK(error_of(with_orbit(good_keplerian, "propagation: {duration: 1 h, step: 2 h}\nanalyses: [propagate]\n")) ==
        "x.yaml:5:14: propagation.step: value 7200 s is longer than propagation.duration (3600 s): expected a step "
        "<= duration");
  CHECK_THAT(error_of(with_orbit(good_keplerian, "propagation: {duration: 1 yr, step: 1 s}\nanalyses: [propagate]\n")),
             Contains("propagation.step: value 1 s gives 31557600 output steps"));
}

TEST_CASE("case loader: the example in cases/README.md loads", "[io][case]") {
  std::ifstream in(std::string(SATFORGE_SOURCE_DIR) + "/cases/README.md");
  REQUIRE(in);
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto begin = readme.find("```yaml\n");
  REQUIRE(begin != std::string::npos);
  const auto end = readme.find("```", begin + 8);
  REQUIRE(end != std::string::npos);
  const case_settings s = load_case_text(readme.substr(begin + 8, end - begin - 8), "cases/README.md");
  CHECK(s.name == "Two-body demonstration");
  CHECK(s.orbit.semi_major_axis == Approx(6878137.0).epsilon(1e-15));
  CHECK(s.propagation.step == 600.0);
}

TEST_CASE("case loader: the numerical example in cases/README.md loads", "[io][case]") {
  const case_settings s = load_case_text(readme_example(1), "cases/README.md");
  CHECK(s.propagation.propagator == propagator_kind::numerical);
  CHECK(s.forces.gravity.model == gravity_model_kind::egm96);
  CHECK(s.forces.gravity.degree == 8);
  CHECK(s.forces.drag.enabled);
  CHECK(s.forces.srp.enabled);
  CHECK(s.forces.third_bodies == std::vector{third_body_id::sun, third_body_id::moon});
  CHECK(s.spacecraft.mass == 55.0);
}

// ---- the numerical propagator: spacecraft, forces and its propagation options ----
// Expected SI values are the file's numbers times the unit definitions (cases/README.md, "Units").

TEST_CASE("case loader: a complete numerical case in SI", "[io][case][numerical]") {
  const case_settings s = load_case_file(data_dir + "numerical_full.yaml");
  const propagation_settings& p = s.propagation;
  CHECK(p.propagator == propagator_kind::numerical);
  CHECK(p.equations == equations_form::cowell);
  CHECK(p.position_tolerance == 1e-3);  // 1 mm
  CHECK(p.eop.source == eop_source::none);
  CHECK(p.duration == 7200.0);
  CHECK(p.step == 60.0);
  const spacecraft_settings& sc = s.spacecraft;
  CHECK(sc.mass == 55.0);
  CHECK(sc.drag_area == 0.25);
  CHECK(sc.drag_coefficient == 2.0);
  CHECK(sc.srp_area == Approx(0.5).epsilon(1e-15));  // 5000 cm^2
  CHECK(sc.reflectivity_coefficient == 1.5);
  const force_settings& f = s.forces;
  CHECK(f.gravity.model == gravity_model_kind::egm96);
  CHECK(f.gravity.degree == 8);
  CHECK(f.gravity.order == 8);
  CHECK(f.drag.enabled);
  const atmosphere_settings& air = s.environment.atmosphere;
  CHECK(air.model == atmosphere_kind::simple_exponential);
  CHECK(air.rho0 == 3.614e-13);
  CHECK(air.h0 == 700e3);
  CHECK(air.scale_height == Approx(88667.0).epsilon(1e-15));  // plain number: km
  CHECK(f.srp.enabled);
  CHECK(f.srp.shadow == shadow_model::cylindrical);
  CHECK(f.srp.moon_shadow);
  CHECK(f.srp.solar_pressure == 4.56e-6);
  CHECK(f.srp.earth_radius == 6378137.0);
  CHECK(f.third_bodies == std::vector{third_body_id::sun, third_body_id::moon});
  CHECK(f.relativity);
  CHECK(f.ephemeris.source == ephemeris_source::analytic);
  CHECK(s.defaults_applied.empty());
}

TEST_CASE("case loader: numerical defaults, drag: true and srp: {shadow: cylindrical}", "[io][case][numerical]") {
  const case_settings s = load_case_text(numerical_case("forces: {drag: true, srp: {shadow: cylindrical}}\n"), "x.yaml");
  CHECK(s.forces.drag.enabled);
  CHECK(s.environment.atmosphere.model == atmosphere_kind::exponential);
  CHECK(s.forces.srp.enabled);
  CHECK(s.forces.srp.shadow == shadow_model::cylindrical);
  CHECK_FALSE(s.forces.srp.moon_shadow);
  CHECK(s.forces.gravity.model == gravity_model_kind::egm96);
  CHECK(s.forces.gravity.degree == 2);
  CHECK(s.forces.gravity.order == 0);
  CHECK(s.forces.third_bodies.empty());
  CHECK_FALSE(s.forces.relativity);
  CHECK(s.spacecraft.mass == 100.0);
  CHECK(s.spacecraft.reflectivity_coefficient == 1.3);
  CHECK(s.propagation.equations == equations_form::modified_equinoctial);
  CHECK(s.propagation.position_tolerance == 1e-5);
  CHECK(s.defaults_applied == std::vector<std::string>{
                                  "orbit.keplerian.raan = 0 deg (default)",
                                  "orbit.keplerian.argument_of_periapsis = 0 deg (default)",
                                  "orbit.keplerian.true_anomaly = 0 deg (default)",
                                  "orbit.gm = 3.986004415e+14 m^3/s^2 (default)",
                                  "propagation.duration = 86400 s (default)",
                                  "propagation.step = 600 s (default)",
                                  "propagation.equations = equinoctial (default)",
                                  "propagation.position_tolerance = 1e-05 m (default)",
                                  "propagation.eop = default (default)",
                                  "spacecraft.mass = 100 kg (default)",
                                  "spacecraft.drag_area = 1 m^2 (default)",
                                  "spacecraft.drag_coefficient = 2.2 (default)",
                                  "spacecraft.srp_area = 1 m^2 (default)",
                                  "spacecraft.reflectivity_coefficient = 1.3 (default)",
                                  "forces.gravity.model = egm96 (default)",
                                  "forces.gravity.degree = 2 (default)",
                                  "forces.gravity.order = 0 (default)",
                                  "forces.srp.moon_shadow = false (default)",
                                  "forces.srp.solar_pressure = 4.53980733564685e-06 N/m^2 (1361 W/m^2 / c) (default)",
                                  "forces.srp.earth_radius = 6378.1363 km (default)",
                                  "forces.third_body = [] (default)",
                                  "forces.relativity = false (default)",
                                  "forces.ephemeris = de421 (default)",
                                  "environment.atmosphere = exponential (default)",
                                  "analyses[0].propagate.frames = [gcrf] (default)",
                                  "analyses[0].propagate.geodetic = true (default)",
                                  "analyses[0].propagate.elements = true (default)",
                                  "output.formats = [text, json, csv] (default)",
                              });
}

TEST_CASE("case loader: other numerical forms", "[io][case][numerical]") {
  // No forces section: the default force model, and drag and SRP off.
  case_settings s = load_case_text(numerical_case(""), "x.yaml");
  CHECK_FALSE(s.forces.drag.enabled);
  CHECK_FALSE(s.forces.srp.enabled);
  CHECK(std::count(s.defaults_applied.begin(), s.defaults_applied.end(), "forces.drag = false (default)") == 1);
  CHECK(std::count(s.defaults_applied.begin(), s.defaults_applied.end(), "forces.srp = false (default)") == 1);
  // point_mass: GM only, no degree or order (and none recorded as a default).
  s = load_case_text(numerical_case("forces: {gravity: {model: point_mass}, srp: false}\n"), "x.yaml");
  CHECK(s.forces.gravity.model == gravity_model_kind::point_mass);
  CHECK(s.forces.gravity.degree == 0);
  CHECK_FALSE(s.forces.srp.enabled);
  for (const std::string& d : s.defaults_applied) CHECK_THAT(d, !Contains("forces.gravity.degree"));
  // zonal to J6; a density in g/cm^3 (1 g/cm^3 = 1000 kg/m^3); plain numbers: kg, m^2, m (tolerance).
  s = load_case_text(numerical_case("forces:\n  gravity: {model: zonal, degree: 6}\n"
                                    "  drag: true\n"
                                    "environment: {atmosphere: simple_exponential, rho0: 3.614e-16 g/cm^3, h0: 700, "
                                    "scale_height: 88.667 km}\n"
                                    "spacecraft: {mass: 4, drag_area: 0.01, srp_area: 300 cm^2}\n"),
                     "x.yaml");
  CHECK(s.forces.gravity.degree == 6);
  CHECK(s.forces.gravity.order == 0);
  CHECK(s.environment.atmosphere.rho0 == Approx(3.614e-13).epsilon(1e-14));
  CHECK(s.environment.atmosphere.h0 == 700e3);
  CHECK(s.spacecraft.mass == 4.0);
  CHECK(s.spacecraft.drag_area == 0.01);
  CHECK(s.spacecraft.srp_area == Approx(0.03).epsilon(1e-15));
  s = load_case_text(with_orbit(good_keplerian, "propagation: {propagator: numerical, position_tolerance: 0.5, "
                                                "eop: eop/finals.csv}\nanalyses: [propagate]\n"),
                     "cases/x.yaml");
  CHECK(s.propagation.position_tolerance == 0.5);  // plain number: m
  CHECK(s.propagation.eop.file == "cases/eop/finals.csv");  // relative to the case file's folder
}

TEST_CASE("case loader: kepler and j2_secular cases record no numerical defaults", "[io][case][numerical]") {
  const case_settings s = load_case_file(data_dir + "circular_minimal.yaml");
  for (const std::string& d : s.defaults_applied) {
    CHECK_THAT(d, !StartsWith("spacecraft.") && !StartsWith("forces.") && !Contains("equations") &&
                      !Contains("position_tolerance"));
  }
  const case_settings j2 = load_case_text(with_orbit(good_keplerian, "propagation: {propagator: j2_secular}\n"
                                                                     "analyses: [propagate]\n"),
                                          "x.yaml");
  CHECK(j2.propagation.propagator == propagator_kind::j2_secular);
  for (const std::string& d : j2.defaults_applied) CHECK_THAT(d, !StartsWith("forces."));
}

TEST_CASE("case loader errors: forces, names with suggestions", "[io][case][numerical][errors]") {
  CHECK(error_of(numerical_case("forces: {gravty: {model: egm96}}\n")) ==
        "x.yaml:6:10: forces.gravty: unknown key 'gravty' (did you mean 'gravity'?): expected one of gravity, drag, "
        "srp, third_body, relativity, ephemeris");
  CHECK(error_of(numerical_case("forces:\n  gravity: {model: egm69, degree: 8}\n")) ==
        "x.yaml:7:20: forces.gravity.model: value 'egm69' is not a known gravity model (did you mean 'egm96'?): "
        "expected one of point_mass, zonal, egm96, jgm3, file");
  CHECK_THAT(error_of(numerical_case("forces: {srp: {shadow: conic}}\n")),
             StartsWith("x.yaml:6:24: forces.srp.shadow: value 'conic' is not a known shadow model (did you mean "
                        "'conical'?): expected one of none, cylindrical, conical"));
  CHECK_THAT(error_of(numerical_case("forces: {third_body: [sun, mooon]}\n")),
             StartsWith("x.yaml:6:28: forces.third_body[1]: value 'mooon' is not a third body (did you mean 'moon'?): "
                        "expected one of sun, moon"));
  CHECK_THAT(error_of(with_orbit(good_keplerian, "propagation: {propagator: numerical, equations: cowel}\n"
                                                 "analyses: [propagate]\n")),
             StartsWith("x.yaml:5:49: propagation.equations: value 'cowel' is not a known form of the equations of "
                        "motion (did you mean 'cowell'?): expected one of equinoctial, cowell"));
  CHECK_THAT(error_of(numerical_case("spacecraft: {mas: 5 kg}\n")),
             StartsWith("x.yaml:6:14: spacecraft.mas: unknown key 'mas' (did you mean 'mass'?)"));
}

TEST_CASE("case loader errors: gravity degree and order", "[io][case][numerical][errors]") {
  // Degree out of range for the model.
  CHECK(error_of(numerical_case("forces:\n  gravity: {model: zonal, degree: 8}\n")) ==
        "x.yaml:7:35: forces.gravity.degree: value '8' is out of range: expected an integer in [2, 6] for model zonal");
  CHECK(error_of(numerical_case("forces:\n  gravity: {model: jgm3, degree: 71, order: 0}\n")) ==
        "x.yaml:7:34: forces.gravity.degree: value '71' is out of range: expected an integer in [2, 70] for model "
        "jgm3");
  CHECK_THAT(error_of(numerical_case("forces: {gravity: {model: egm96, degree: 121}}\n")),
             Contains("forces.gravity.degree: value '121' is out of range: expected an integer in [2, 120] for model "
                      "egm96"));
  CHECK_THAT(error_of(numerical_case("forces: {gravity: {degree: 8.5}}\n")),
             Contains("forces.gravity.degree: value '8.5' is not an integer: expected an integer in [2, 120]"));
  // Order greater than the degree; zonal takes order 0 only.
  CHECK(error_of(numerical_case("forces:\n  gravity: {model: egm96, degree: 8, order: 9}\n")) ==
        "x.yaml:7:45: forces.gravity.order: value '9' is greater than the degree (8): expected an integer in [0, 8] "
        "(0 <= order <= degree)");
  CHECK_THAT(error_of(numerical_case("forces: {gravity: {model: zonal, degree: 4, order: 2}}\n")),
             Contains("forces.gravity.order: value '2' is out of range: expected 0 for model zonal (zonal terms only)"));
  // point_mass takes neither.
  CHECK_THAT(error_of(numerical_case("forces: {gravity: {model: point_mass, degree: 2}}\n")),
             Contains("forces.gravity.degree: value '2' is given for model point_mass: expected no degree or order for "
                      "point_mass (GM only)"));
}

TEST_CASE("case loader errors: drag and third bodies", "[io][case][numerical][errors]") {
  // simple_exponential needs rho0, h0 and scale_height; the other atmospheres take none of them.
  CHECK(error_of(numerical_case("forces: {drag: true}\n"
                                "environment: {atmosphere: simple_exponential, h0: 700 km, scale_height: 88 km}\n")) ==
        "x.yaml:7:14: environment: missing required key 'rho0': expected a density > 0 for atmosphere "
        "simple_exponential, e.g. 3.614e-13 kg/m^3");
  CHECK_THAT(error_of(numerical_case("environment: {atmosphere: exponential, rho0: 1e-12}\n")),
             Contains("environment.rho0: value '1e-12' is given for atmosphere exponential: expected rho0 only "
                      "with atmosphere: simple_exponential"));
  CHECK_THAT(error_of(numerical_case("environment: {atmosphere: simple_exponential, rho0: 1e-12 kg/m^2, h0: 0, "
                                     "scale_height: 50}\n")),
             Contains("environment.rho0: value '1e-12 kg/m^2' is not a density: expected a density > 0, e.g. "
                      "3.614e-13 kg/m^3"));
  CHECK_THAT(error_of(numerical_case("environment: {atmosphere: simple_exponential, rho0: 1e-12, h0: 0, "
                                     "scale_height: 0 km}\n")),
             Contains("environment.scale_height: value '0 km' is out of range: expected a length > 0"));
  CHECK_THAT(error_of(numerical_case("forces: {drag: yes}\n")),
             StartsWith("x.yaml:6:16: forces.drag: value 'yes' is not a boolean: expected true or false"));
  // The atmosphere is no longer a drag setting: the old map form names its new place.
  CHECK(error_of(numerical_case("forces: {drag: {atmosphere: us1976}}\n")) ==
        "x.yaml:6:16: forces.drag: value '{atmosphere: us1976}' is a map: the atmosphere and its parameters are "
        "given in the environment section (cases/README.md): expected true or false (the atmosphere is "
        "environment.atmosphere, e.g. environment: {atmosphere: nrlmsise00})");
  // Each third body at most once.
  CHECK(error_of(numerical_case("forces:\n  third_body: [sun, moon, sun]\n")) ==
        "x.yaml:7:27: forces.third_body[2]: value 'sun' repeats third_body[0] (at x.yaml:7:16): expected each body "
        "at most once");
}

TEST_CASE("case loader errors: numerical settings with another propagator", "[io][case][numerical][errors]") {
  // forces (or spacecraft) with kepler, given or by default.
  CHECK(error_of(with_orbit(good_keplerian, "propagation: {propagator: kepler}\nforces: {drag: true}\n"
                                            "analyses: [propagate]\n")) ==
        "x.yaml:6:9: forces: forces are used only by propagator: numerical, but propagation.propagator is kepler (at "
        "x.yaml:5:27): expected propagation.propagator: numerical (or no forces section), or an analysis that uses them: lifetime");
  CHECK(error_of(with_orbit(good_keplerian, "forces:\n  drag: true\nanalyses: [propagate]\n")) ==
        "x.yaml:5:1: forces: forces are used only by propagator: numerical, but propagation.propagator is kepler (the "
        "default): expected propagation.propagator: numerical (or no forces section), or an analysis that uses them: lifetime");
  CHECK_THAT(error_of(with_orbit(good_keplerian, "spacecraft: {mass: 5}\npropagation: {propagator: j2_secular}\n"
                                                 "analyses: [propagate]\n")),
             StartsWith("x.yaml:5:13: spacecraft: spacecraft properties are used only by propagator: numerical, but "
                        "propagation.propagator is j2_secular (at x.yaml:6:27)"));
  // equations and position_tolerance with kepler.
  CHECK(error_of(with_orbit(good_keplerian, "propagation: {equations: cowell}\nanalyses: [propagate]\n")) ==
        "x.yaml:5:26: propagation.equations: value 'cowell' is used only by propagator: numerical, but "
        "propagation.propagator is kepler (the default): expected propagation.propagator: numerical (or no equations)");
  CHECK_THAT(error_of(with_orbit(good_keplerian, "propagation: {propagator: kepler, position_tolerance: 1 m}\n"
                                                 "analyses: [propagate]\n")),
             StartsWith("x.yaml:5:55: propagation.position_tolerance: value '1 m' is used only by propagator: "
                        "numerical, but propagation.propagator is kepler (at x.yaml:5:27)"));
}

TEST_CASE("case loader errors: numerical values out of range", "[io][case][numerical][errors]") {
  CHECK(error_of(with_orbit(good_keplerian, "propagation: {propagator: numerical, position_tolerance: 0 m}\n"
                                            "analyses: [propagate]\n")) ==
        "x.yaml:5:58: propagation.position_tolerance: value '0 m' is out of range: expected a length > 0 and <= 1000 "
        "m, e.g. 1e-5 m");
  CHECK_THAT(error_of(with_orbit(good_keplerian, "propagation: {propagator: numerical, position_tolerance: -1e-5}\n"
                                                 "analyses: [propagate]\n")),
             Contains("propagation.position_tolerance: value '-1e-5' is out of range"));
  CHECK_THAT(error_of(with_orbit(good_keplerian, "propagation: {propagator: numerical, position_tolerance: 2 km}\n"
                                                 "analyses: [propagate]\n")),
             Contains("propagation.position_tolerance: value '2 km' is out of range"));
  CHECK(error_of(numerical_case("spacecraft:\n  reflectivity_coefficient: 2.5\n")) ==
        "x.yaml:7:29: spacecraft.reflectivity_coefficient: value '2.5' is out of range: expected a number in [0, 2] "
        "(1 absorbing, 2 specular mirror), e.g. 1.3");
  CHECK_THAT(error_of(numerical_case("spacecraft: {mass: 0 kg}\n")),
             StartsWith("x.yaml:6:20: spacecraft.mass: value '0 kg' is out of range: expected a mass > 0"));
  CHECK_THAT(error_of(numerical_case("spacecraft: {drag_area: 1 m}\n")),
             StartsWith("x.yaml:6:25: spacecraft.drag_area: value '1 m' is a length: expected an area"));
}

TEST_CASE("case loader errors: j2_secular needs an ellipse", "[io][case][numerical][errors]") {
  CHECK(error_of(with_orbit("  keplerian: {semi_major_axis: -20000, eccentricity: 1.5, inclination: 10}\n",
                            "propagation: {propagator: j2_secular}\nanalyses: [propagate]\n")) ==
        "x.yaml:4:14: orbit.keplerian.eccentricity: value 1.5 is not the eccentricity of an ellipse: expected e < 1 "
        "for propagator: j2_secular (kepler or numerical for e >= 1)");
}

TEST_CASE("case loader: Harris-Priester and NRLMSISE-00 drag with their parameters", "[io][case]") {
  const std::string head = R"(name: atmospheres
epoch: 2005-01-01T00:00:00Z
orbit:
  circular: {altitude: 400 km, inclination: 51.6 deg}
propagation: {propagator: numerical}
forces: {drag: true}
)";
  const case_settings msis = load_case_text(
      head + "environment: {atmosphere: nrlmsise00, space_weather: {constant: {f107: 80, f107a: 85, ap: 15}}}\n"
             "analyses: [propagate]\n",
      "msis.yaml");
  CHECK(msis.environment.atmosphere.model == atmosphere_kind::nrlmsise00);
  CHECK(msis.environment.space_weather.f107 == 80.0);
  CHECK(msis.environment.space_weather.f107a == 85.0);
  CHECK(msis.environment.space_weather.ap == 15.0);
  const case_settings hp = load_case_text(
      head + "environment: {atmosphere: harris_priester, harris_priester_exponent: 6}\nanalyses: [propagate]\n", "hp.yaml");
  CHECK(hp.environment.atmosphere.harris_priester_exponent == 6.0);
  // a parameter of another atmosphere is an error naming the key, the value and where it belongs
  CHECK_THROWS_WITH(load_case_text(head + "environment: {atmosphere: harris_priester, space_weather: default}\n"
                                          "analyses: [propagate]\n",
                                   "bad.yaml"),
                    Catch::Contains("bad.yaml:7:") && Catch::Contains("environment.space_weather") &&
                        Catch::Contains("'default'") && Catch::Contains("space_weather only with atmosphere: nrlmsise00"));
  // A range: validate()'s (the loader reads only).
  CHECK_THROWS_WITH(load_case_text(head + "environment: {atmosphere: nrlmsise00, space_weather: {constant: {ap: 500}}}\n"
                                          "analyses: [propagate]\n",
                                   "ap.yaml")
                        .validate(),
                    Catch::Contains("environment.space_weather.constant.ap") && Catch::Contains("[0, 400]"));
}
