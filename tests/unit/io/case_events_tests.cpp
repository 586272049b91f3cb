// The case loader and validate() on propagation.events and forces.gravity.file: what they read
// (in SI) and the messages of each error class (file:line:column, key, value, expected).
#include <catch2/catch.hpp>

#include <string>

#include "case_error_of.hpp"
#include "readme_example.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/io/case_loader.hpp"

using namespace satforge;
using Catch::Matchers::Contains;
using satforge::test::error_of;
using satforge::test::readme_example;

namespace {

/// A numerical case (lines 1-4 name, epoch, orbit), line 5 "propagation:", its keys from line 6
/// (`propagation` indented by 2), then analyses.
std::string with_propagation(const std::string& propagation) {
  return "name: test\nepoch: 2005-01-01T00:00:00Z\norbit:\n"
         "  keplerian: {semi_major_axis: 7000 km, eccentricity: 0.01, inclination: 98 deg}\n"
         "propagation:\n" + propagation + "analyses: [propagate]\n";
}

std::string with_events(const std::string& events) {
  return with_propagation("  propagator: numerical\n  duration: 1 day\n  events: " + events + "\n");
}

}  // namespace

TEST_CASE("case loader: propagation.events of every form, in SI", "[io][case][events]") {
  const case_settings s = load_case_text(
      with_events("[ascending_node, umbra, {event: node, direction: decreasing, name: south},\n"
                  "    {altitude: 150 km, direction: decreasing, stop: true}, {date: 2005-01-01T12:00:00Z},\n"
                  "    {at: 2 h, stop: true}, {manoeuvre: {at: 90 min, delta_v: [0, 10, 0.5 m/s], frame: vnc, "
                  "isp: 220 s}},\n    {manoeuvre: {at: 2005-01-01T03:00:00Z, delta_v: [1, 0, 0]}}]"),
      "x.yaml");
  const std::vector<event_settings>& e = s.propagation.events;
  REQUIRE(e.size() == 8);
  CHECK(e[0].kind() == event_kind::ascending_node);
  CHECK_FALSE(e[0].direction);
  CHECK_FALSE(e[0].stop);
  CHECK(e[0].where.line == 8);
  CHECK(e[1].kind() == event_kind::umbra);
  CHECK(e[2].kind() == event_kind::node);
  CHECK(*e[2].direction == event_direction::decreasing);
  CHECK(e[2].name == "south");
  CHECK(std::get<altitude_event_settings>(e[3].event).altitude == 150e3);
  CHECK(e[3].stop);
  CHECK(default_event_name(e[3], s.start) == "altitude 150 km (decreasing)");
  CHECK(std::get<date_event_settings>(e[4].event).at.resolve(s.start) - s.start == 43200.0);
  CHECK(std::get<date_event_settings>(e[5].event).at.after_start == 7200.0);
  CHECK(e[5].stop);
  const auto& m = std::get<manoeuvre_event_settings>(e[6].event);
  CHECK(m.at.after_start == 5400.0);
  CHECK(m.delta_v == vec3(0.0, 10.0, 0.5));  // plain numbers in m/s here
  CHECK(m.frame == manoeuvre_frame::vnc);
  CHECK(m.specific_impulse == 220.0);
  const auto& m2 = std::get<manoeuvre_event_settings>(e[7].event);
  CHECK(m2.at.resolve(s.start) - s.start == 10800.0);
  CHECK(m2.frame == manoeuvre_frame::rsw);  // the default
  CHECK(m2.specific_impulse == 0.0);        // no mass change
}

TEST_CASE("case loader errors: propagation.events names, forms and values", "[io][case][events][errors]") {
  CHECK(error_of(with_events("[apoapsys]")) ==
        "x.yaml:8:12: propagation.events[0]: value 'apoapsys' is not an event (did you mean 'apoapsis'?): expected "
        "one of ascending_node, descending_node, node, periapsis, apoapsis, apsis, umbra, penumbra");
  CHECK(error_of(with_events("[altitude]")) ==
        "x.yaml:8:12: propagation.events[0]: value 'altitude' needs parameters: expected {altitude: 150 km} (and "
        "direction, stop)");
  CHECK_THAT(error_of(with_events("[{altitude: 150 km, direction: decreasin}]")),
             Contains("x.yaml:8:42: propagation.events[0].direction: value 'decreasin' is not an event direction "
                      "(did you mean 'decreasing'?): expected one of increasing, decreasing, both"));
  CHECK_THAT(error_of(with_events("[{altitude: 150 km, stopp: true}]")),
             Contains("unknown key 'stopp' (did you mean 'stop'?)"));
  CHECK_THAT(error_of(with_events("[{altitude: 150 km, date: 2005-01-01T12:00:00Z}]")),
             Contains("x.yaml:8:37: propagation.events[0].date: a second event (propagation.events[0].altitude is "
                      "given at x.yaml:8:23)"));
  CHECK_THAT(error_of(with_events("[{stop: true}]")), Contains("x.yaml:8:12: propagation.events[0]: no event is given"));
  CHECK_THAT(error_of(with_events("[{altitude: 150 kg}]")), Contains("x.yaml:8:23: propagation.events[0].altitude"));
  CHECK_THAT(error_of(with_events("[{at: tomorrow}]")),
             Contains("propagation.events[0].at: value 'tomorrow' is neither a time nor an epoch"));
  CHECK_THAT(error_of(with_events("[{manoeuvre: {at: 1 h, delta_v: [0, 10, 0], frame: rws}}]")),
             Contains("propagation.events[0].manoeuvre.frame: value 'rws' is not a manoeuvre frame (did you mean "
                      "'rsw'?): expected one of rsw, vnc, lvlh, lvlh_ccsds, gcrf"));
  CHECK_THAT(error_of(with_events("[{manoeuvre: {at: 1 h}}]")), Contains("missing required key 'delta_v'"));
  // validate(): the values, at the event's position.
  CHECK(error_of(with_events("[{event: ascending_node, direction: decreasing}]")) ==
        "x.yaml:8:12: propagation.events[0].direction: value 'decreasing' is given for ascending_node, which has its "
        "own direction: expected no direction, or node / apsis with a direction");
  CHECK_THAT(error_of(with_events("[{at: 2 h, direction: increasing}]")),
             Contains("propagation.events[0].direction: value 'increasing' is given for a date event, which happens "
                      "once"));
  CHECK(error_of(with_events("[umbra, {at: 2 day}]")) ==
        "x.yaml:8:19: propagation.events[1].at: value 172800 s is not inside the propagation (172800 s after the start "
        "2005-01-01T00:00:00.000Z): expected an instant strictly between the start and the end (0 s and 86400 s after "
        "the start)");
  CHECK_THAT(error_of(with_events("[{date: 2004-12-31T00:00:00Z}]")),
             Contains("propagation.events[0].date: value '2004-12-31T00:00:00.000Z' is not inside the propagation"));
  CHECK_THAT(error_of(with_events("[{altitude: -1 km}]")),
             Contains("x.yaml:8:12: propagation.events[0].altitude: value -1 km is out of range: expected a geodetic "
                      "height >= 0, e.g. 150 km"));
  CHECK_THAT(error_of(with_events("[{manoeuvre: {at: 1 h, delta_v: [0, 1, 0], isp: -1 s}}]")),
             Contains("propagation.events[0].manoeuvre.isp: value -1 s is out of range"));
  // Only the numerical propagator detects events.
  CHECK_THAT(error_of(with_propagation("  propagator: kepler\n  events: [umbra]\n")),
             Contains("x.yaml:7:11: propagation.events: value '[umbra]' is used only by propagator: numerical, but "
                      "propagation.propagator is kepler (at x.yaml:6:15)"));
}

TEST_CASE("validate: events built in code", "[io][validate][events]") {
  case_settings s = load_case_text(with_events("[]"), "x.yaml");
  s.propagation.events.push_back(event_settings::at(event_time{std::nullopt, -5.0}));
  CHECK_THAT(error_of(s), Contains("propagation.events[0].at: value -5 s is not inside the propagation"));
  s.propagation.events = {event_settings::crossing(event_kind::penumbra)};
  s.propagation.events[0].event = crossing_event_settings{event_kind::manoeuvre};
  CHECK_THAT(error_of(s), Contains("propagation.events[0]: value 'manoeuvre' needs parameters"));
  s.propagation.events = {event_settings::crossing(event_kind::umbra)};
  s.propagation.propagator = propagator_kind::kepler;
  CHECK_THAT(error_of(s), Contains("propagation.events: value [umbra] is used only by propagator: "
                                            "numerical"));
  CHECK_THROWS_WITH(event_settings::crossing(event_kind::altitude), Contains("event 'altitude' needs parameters"));
}

TEST_CASE("case loader: forces.gravity.file relative to the case, checked against the file", "[io][case][gravity]") {
  const std::string folder = std::string(SATFORGE_TEST_DATA_DIR) + "/cases/";
  auto gravity_case = [](const std::string& gravity) {
    return "name: test\nepoch: 2005-01-01T00:00:00Z\norbit:\n"
           "  circular: {altitude: 500 km, inclination: 97.4 deg}\n"
           "propagation: {propagator: numerical}\nforces:\n  gravity: " + gravity + "\nanalyses: [propagate]\n";
  };
  const case_settings s = load_case_text(gravity_case("{file: ../gravity/egm96_degree4.gfc, degree: 4, order: 3}"),
                                         folder + "x.yaml");
  CHECK(s.forces.gravity.model == gravity_model_kind::file);
  CHECK(s.forces.gravity.file == std::string(SATFORGE_TEST_DATA_DIR) + "/gravity/egm96_degree4.gfc");
  CHECK(s.forces.gravity.degree == 4);
  CHECK(s.forces.gravity.order == 3);
  auto error_in_folder = [&](const std::string& gravity) {
    try {
      load_case_text(gravity_case(gravity), folder + "x.yaml").validate();  // the one check
    } catch (const invalid_input& e) {
      return std::string(e.what());
    }
    FAIL("no error for " << gravity);
    return std::string();
  };
  CHECK(error_in_folder("{file: ../gravity/egm96_degree4.gfc, degree: 5}") ==
        folder + "x.yaml:7:12: forces.gravity.degree: value 5 is out of range for file " + std::string(SATFORGE_TEST_DATA_DIR) +
            "/gravity/egm96_degree4.gfc: expected an integer in [2, 4] (the file's max_degree 4)");
  CHECK_THAT(error_in_folder("{file: missing.gfc}"),
             Contains(folder + "x.yaml:7:12: forces.gravity.file: value '" + folder + "missing.gfc' cannot be read (" +
                      folder + "missing.gfc: cannot open the ICGEM gravity-field file): expected the path of a "
                      "readable ICGEM .gfc file"));
  CHECK_THAT(error_in_folder("{file: x.gfc, model: egm96}"),
             Contains("x.yaml:7:19: forces.gravity.file: value 'x.gfc' is given together with model egm96 (at "));
  CHECK_THAT(error_in_folder("{model: file}"),
             Contains("x.yaml:7:20: forces.gravity.model: value 'file' is given without forces.gravity.file"));
  CHECK_THAT(error_in_folder("{model: file, file: missing.gfc}"), Contains("forces.gravity.file: value '") &&
                                                                      Contains("missing.gfc' cannot be read"));
  CHECK_THAT(error_in_folder("{file: ../gravity/README.md}"), Contains("forces.gravity.file: value '") &&
                                                                  Contains("no end_of_head line"));
}

TEST_CASE("case loader: the events example in cases/README.md loads", "[io][case][events]") {
  const case_settings s = load_case_text(readme_example(3), "cases/README.md");
  REQUIRE(s.propagation.events.size() == 4);
  CHECK(s.propagation.events[1].name == "eclipse entry");
  CHECK(*s.propagation.events[1].direction == event_direction::decreasing);
  CHECK(std::get<manoeuvre_event_settings>(s.propagation.events[2].event).at.after_start == 1200.0);
  CHECK(s.propagation.events[3].stop);
}
