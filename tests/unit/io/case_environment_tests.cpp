// The case's `environment:` section: the atmosphere model, its parameters and the space-weather
// source, as the loader reads them (SI values, defaults recorded) and the errors it gives
// (file:line:column, dotted key, value as written, what was expected). Expected values are the
// case text's numbers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "satforge/core/errors.hpp"
#include "satforge/io/case_loader.hpp"
#include "case_error_of.hpp"

using namespace satforge;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

/// A numerical case with drag: lines 1-6 are fixed, `environment` starts on line 7.
std::string drag_case(const std::string& environment) {
  return "name: test\nepoch: 2005-01-01T00:00:00Z\norbit:\n"
         "  keplerian: {semi_major_axis: 7000 km, eccentricity: 0.01, inclination: 98 deg}\n"
         "propagation: {propagator: numerical}\nforces: {drag: true}\n" +
         environment + "analyses: [propagate]\n";
}

using satforge::test::error_of;

bool has(const std::vector<std::string>& notes, const std::string& note) {
  return std::find(notes.begin(), notes.end(), note) != notes.end();
}

using source = space_weather_settings::source;

}  // namespace

TEST_CASE("environment: atmosphere names and parameters", "[io][case][environment]") {
  case_settings s = load_case_text(drag_case(""), "x.yaml");
  CHECK(s.environment.atmosphere.model == atmosphere_kind::exponential);
  CHECK(has(s.defaults_applied, "environment.atmosphere = exponential (default)"));
  s = load_case_text(drag_case("environment: {atmosphere: harris_priester, harris_priester_exponent: 6}\n"), "x.yaml");
  CHECK(s.environment.atmosphere.model == atmosphere_kind::harris_priester);
  CHECK(s.environment.atmosphere.harris_priester_exponent == 6.0);
  CHECK(s.environment.where.line == 7);
  s = load_case_text(drag_case("environment: {atmosphere: harris_priester}\n"), "x.yaml");
  CHECK(has(s.defaults_applied, "environment.harris_priester_exponent = 4 (default)"));
  // No drag: the environment's defaults are not listed (nothing uses them).
  s = load_case_text("name: test\nepoch: 2005-01-01T00:00:00Z\norbit:\n"
                     "  circular: {altitude: 500 km, inclination: 98 deg}\nanalyses: [propagate]\n",
                     "x.yaml");
  for (const std::string& d : s.defaults_applied) CHECK_THAT(d, !StartsWith("environment"));
}

TEST_CASE("environment: the space-weather sources", "[io][case][environment]") {
  // nrlmsise00 without a source: the shipped file, noted as a default.
  case_settings s = load_case_text(drag_case("environment: {atmosphere: nrlmsise00}\n"), "x.yaml");
  CHECK(s.environment.space_weather.kind == source::file);
  CHECK(s.environment.space_weather.file == "default");
  CHECK_FALSE(s.environment.space_weather.fallback_to_predictions);
  CHECK(has(s.defaults_applied,
            "environment.space_weather = default (data/space_weather/SW-All.csv, no fallback to predictions) (default)"));
  // A path, relative to the case file's folder.
  s = load_case_text(drag_case("environment: {atmosphere: nrlmsise00, space_weather: sw/SpaceWeather-All-v1.2.txt}\n"),
                     "cases/x.yaml");
  CHECK(s.environment.space_weather.file == "cases/sw/SpaceWeather-All-v1.2.txt");
  // The file form with the fallback to predictions.
  s = load_case_text(drag_case("environment:\n  atmosphere: nrlmsise00\n"
                               "  space_weather: {file: default, fallback_to_predictions: true, predicted_ap: 12}\n"),
                     "x.yaml");
  CHECK(s.environment.space_weather.kind == source::file);
  CHECK(s.environment.space_weather.fallback_to_predictions);
  CHECK(s.environment.space_weather.predicted_ap == 12.0);
  // Constant indices.
  s = load_case_text(drag_case("environment:\n  atmosphere: nrlmsise00\n"
                               "  space_weather: {constant: {f107: 80, f107a: 90, ap: 4}}\n"),
                     "x.yaml");
  CHECK(s.environment.space_weather.kind == source::constant);
  CHECK(s.environment.space_weather.f107 == 80.0);
  CHECK(s.environment.space_weather.f107a == 90.0);
  CHECK(s.environment.space_weather.ap == 4.0);
  s = load_case_text(drag_case("environment: {atmosphere: nrlmsise00, space_weather: {constant: {f107: 70}}}\n"), "x.yaml");
  CHECK(has(s.defaults_applied, "environment.space_weather.constant.f107a = 150 sfu (default)"));
  CHECK(has(s.defaults_applied, "environment.space_weather.constant.ap = 15 (default)"));
  // The mission-study table.
  s = load_case_text(drag_case("environment:\n  atmosphere: nrlmsise00\n  space_weather:\n    monthly_f107:\n"
                               "      2005: [102, 97, 90, 86, 99, 93, 96, 92, 91, 77, 86, 90]\n"
                               "      2006: [83, 76, 75, 89, 81, 80, 76, 79, 77, 74, 87, 84]\n"
                               "    ap: 15\n"),
                     "x.yaml");
  CHECK(s.environment.space_weather.kind == source::monthly_table);
  REQUIRE(s.environment.space_weather.monthly_f107.size() == 2);
  CHECK(s.environment.space_weather.monthly_f107.at(2005)[0] == 102.0);
  CHECK(s.environment.space_weather.monthly_f107.at(2006)[11] == 84.0);
  CHECK(s.environment.space_weather.ap == 15.0);
}

TEST_CASE("environment errors", "[io][case][environment][errors]") {
  // (the list of names grows with the models: its start only)
  CHECK_THAT(error_of(drag_case("environment: {atmosphere: nrlmsise01}\n")),
             StartsWith("x.yaml:7:27: environment.atmosphere: value 'nrlmsise01' is not a known atmosphere (did you "
                        "mean 'nrlmsise00'?): expected one of exponential, simple_exponential, us1976, harris_priester, "
                        "nrlmsise00"));
  CHECK(error_of(drag_case("environment: {atmosphere: us1976, space_weather: default}\n")) ==
        "x.yaml:7:50: environment.space_weather: value 'default' is given for atmosphere us1976, which uses no space "
        "weather: expected space_weather only with atmosphere: nrlmsise00, or with an analysis that reads it: "
        "atomic_oxygen, debris");
  CHECK(error_of(drag_case("environment: {atmosphere: us1976, harris_priester_exponent: 2}\n")) ==
        "x.yaml:7:61: environment.harris_priester_exponent: value '2' is given for atmosphere us1976: expected "
        "harris_priester_exponent only with atmosphere: harris_priester");
  CHECK_THAT(error_of(drag_case("environment: {atmosphere: harris_priester, harris_priester_exponent: 30}\n")),
             StartsWith("x.yaml:7:70: environment.harris_priester_exponent: value '30' is out of range: expected an "
                        "exponent in (0, 20]"));
  // Two sources, a key of another form, values out of range.
  const std::string nrl = "environment:\n  atmosphere: nrlmsise00\n  space_weather: ";
  CHECK_THAT(error_of(drag_case(nrl + "{file: default, constant: {f107: 70}}\n")),
             StartsWith("x.yaml:9:44: environment.space_weather.constant: a second space-weather source "
                        "(environment.space_weather.file is given at x.yaml:9:25)"));
  CHECK_THAT(error_of(drag_case(nrl + "{constant: {f107: 70}, fallback_to_predictions: true}\n")),
             StartsWith("x.yaml:9:66: environment.space_weather.fallback_to_predictions: value 'true' is given with "
                        "constant: expected fallback_to_predictions only with file"));
  CHECK(error_of(drag_case(nrl + "{file: default, predicted_ap: 12}\n")) ==
        "x.yaml:9:48: environment.space_weather.predicted_ap: value '12' is given without the fallback to "
        "predictions: expected predicted_ap only with fallback_to_predictions: true");
  CHECK(error_of(drag_case(nrl + "{constant: {f107: 0}}\n")) ==
        "x.yaml:9:36: environment.space_weather.constant.f107: value '0' is out of range: expected a solar flux "
        "index in (0, 1000] sfu, e.g. 150");
  CHECK(error_of(drag_case(nrl + "{constant: {ap: 500}}\n")) ==
        "x.yaml:9:34: environment.space_weather.constant.ap: value '500' is out of range: expected an Ap index in "
        "[0, 400], e.g. 15");
  CHECK_THAT(error_of(drag_case(nrl + "{ap: 15}\n")),
             StartsWith("x.yaml:9:18: environment.space_weather: no space-weather source is given: expected default, "
                        "the path of a space-weather file"));
  CHECK_THAT(error_of(drag_case(nrl + "{monthly_f107: {2005: [100, 100]}}\n")),
             StartsWith("x.yaml:9:40: environment.space_weather.monthly_f107.2005: value '[100, 100]' has 2 values: "
                        "expected 12 monthly mean F10.7 values [sfu], January first"));
  CHECK_THAT(error_of(drag_case(nrl + "{monthly_f107: {2005: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], "
                                      "2007: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}}\n")),
             Contains("environment.space_weather.monthly_f107.2007: year 2007 does not follow 2005: expected "
                      "consecutive years in order"));
  CHECK_THAT(error_of(drag_case(nrl + "{monthly_f107: {y2005: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}}\n")),
             Contains("environment.space_weather.monthly_f107.y2005: year 'y2005' is not a year: expected an integer "
                      "year, e.g. 2005"));
  CHECK_THAT(error_of(drag_case(nrl + "{monthly_f107: {2005: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, -1]}}\n")),
             Contains("environment.space_weather.monthly_f107.2005[11]: value '-1' is out of range: expected a solar "
                      "flux index in (0, 1000] sfu"));
  CHECK_THAT(error_of(drag_case(nrl + "{monthly_f107: {2005: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}, ap: -1}\n")),
             Contains("environment.space_weather.ap: value '-1' is out of range: expected an Ap index in [0, 400]"));
}

TEST_CASE("environment: settings built in code are validated", "[io][validate][environment]") {
  case_settings s = load_case_text(drag_case("environment: {atmosphere: nrlmsise00}\n"), "x.yaml");
  s.environment.space_weather.kind = source::monthly_table;
  s.environment.space_weather.monthly_f107 = {{2005, {100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100}},
                                              {2007, {100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100, 100}}};
  CHECK_THROWS_WITH(s.validate(), "x.yaml:7:27: environment.space_weather.monthly_f107.2007: value 2007 does not "
                                  "follow 2005: expected consecutive years");
  s.environment.space_weather = {};
  s.environment.space_weather.predicted_ap = 10.0;
  CHECK_THROWS_WITH(s.validate(), Contains("environment.space_weather.predicted_ap: value 10 is given without the "
                                           "fallback to predictions"));
  s.environment.space_weather = {};
  s.environment.space_weather.kind = source::constant;
  s.environment.space_weather.f107a = -1.0;
  CHECK_THROWS_WITH(s.validate(), Contains("environment.space_weather.constant.f107a: value -1 sfu is out of range"));
  s.environment.space_weather = {};
  s.environment.space_weather.file.clear();
  CHECK_THROWS_WITH(s.validate(), Contains("environment.space_weather.file: value '' is empty"));
}

TEST_CASE("environment: the JB2008 indices (space_weather: {jb2008: ...})", "[io][case][environment][jb2008]") {
  // jb2008 without a source: the shipped SOLFSMY.TXT and DTCFILE.TXT, noted as a default.
  case_settings s = load_case_text(drag_case("environment: {atmosphere: jb2008}\n"), "x.yaml");
  CHECK(s.environment.space_weather.kind == source::file);  // the CSSI default, which jb2008 does not read
  CHECK(has(s.defaults_applied,
            "environment.space_weather = {jb2008: default} (data/space_weather/SOLFSMY.TXT and DTCFILE.TXT) (default)"));
  s = load_case_text(drag_case("environment: {atmosphere: jb2008, space_weather: {jb2008: default}}\n"), "x.yaml");
  CHECK(s.environment.space_weather.kind == source::jb2008);
  CHECK(s.environment.space_weather.jb2008_solfsmy == "default");
  CHECK(s.environment.space_weather.jb2008_dtcfile == "default");
  CHECK_FALSE(s.environment.space_weather.jb2008_constant);
  // Other files, relative to the case file's folder; one left out is the shipped one (noted).
  s = load_case_text(drag_case("environment:\n  atmosphere: jb2008\n"
                               "  space_weather: {jb2008: {solfsmy: sw/SOLFSMY.TXT, dtcfile: /data/DTCFILE.TXT}}\n"),
                     "cases/x.yaml");
  CHECK(s.environment.space_weather.kind == source::jb2008);
  CHECK(s.environment.space_weather.jb2008_solfsmy == "cases/sw/SOLFSMY.TXT");
  CHECK(s.environment.space_weather.jb2008_dtcfile == "/data/DTCFILE.TXT");
  s = load_case_text(drag_case("environment:\n  atmosphere: jb2008\n  space_weather: {jb2008: {solfsmy: SOLFSMY.TXT}}\n"),
                     "cases/x.yaml");
  CHECK(s.environment.space_weather.jb2008_dtcfile == "default");
  CHECK(has(s.defaults_applied,
            "environment.space_weather.jb2008.dtcfile = default (data/space_weather/DTCFILE.TXT) (default)"));
  // Constant indices: the daily ones required, the 81-day means default to them, dTc to 0 K.
  s = load_case_text(drag_case("environment:\n  atmosphere: jb2008\n  space_weather:\n    jb2008:\n      constant: "
                               "{f10: 150, f10b: 140, s10: 145, m10: 148, y10: 130, y10b: 128, dstdtc: 50}\n"),
                     "x.yaml");
  REQUIRE(s.environment.space_weather.jb2008_constant);
  const jb2008_indices& c = *s.environment.space_weather.jb2008_constant;
  CHECK(c.f10 == 150.0);
  CHECK(c.f10b == 140.0);
  CHECK(c.s10 == 145.0);
  CHECK(c.s10b == 145.0);
  CHECK(c.m10 == 148.0);
  CHECK(c.m10b == 148.0);
  CHECK(c.y10 == 130.0);
  CHECK(c.y10b == 128.0);
  CHECK(c.dstdtc == 50.0);
  CHECK(has(s.defaults_applied, "environment.space_weather.jb2008.constant.s10b = 145 sfu (default)"));
  CHECK(has(s.defaults_applied, "environment.space_weather.jb2008.constant.m10b = 148 sfu (default)"));
  s = load_case_text(drag_case("environment:\n  atmosphere: jb2008\n  space_weather: {jb2008: {constant: "
                               "{f10: 150, s10: 145, m10: 148, y10: 130}}}\n"),
                     "x.yaml");
  CHECK(s.environment.space_weather.jb2008_constant->dstdtc == 0.0);
  CHECK(has(s.defaults_applied, "environment.space_weather.jb2008.constant.dstdtc = 0 K (default)"));
  // With an analysis that reads F10.7 and Ap, jb2008 may take a CSSI source for that analysis.
  s = load_case_text("name: test\nepoch: 2005-01-01T00:00:00Z\norbit:\n"
                     "  circular: {altitude: 500 km, inclination: 98 deg}\n"
                     "environment: {atmosphere: jb2008, space_weather: {constant: {f107: 80}}}\n"
                     "analyses: [propagate, atomic_oxygen]\n",
                     "x.yaml");
  CHECK(s.environment.space_weather.kind == source::constant);
}

TEST_CASE("environment errors: the JB2008 indices", "[io][case][environment][errors][jb2008]") {
  const std::string jb = "environment:\n  atmosphere: jb2008\n  space_weather: ";
  CHECK(error_of(drag_case(jb + "default\n")) ==
        "x.yaml:9:18: environment.space_weather: value 'default' is a CSSI source (F10.7, Ap) given for atmosphere "
        "jb2008, which reads SOLFSMY.TXT and DTCFILE.TXT: expected {jb2008: default}, {jb2008: {solfsmy: <path>, "
        "dtcfile: <path>}} (each default or a path relative to the case file) or {jb2008: {constant: {f10: 150, s10: "
        "140, m10: 145, y10: 130, f10b, s10b, m10b, y10b, dstdtc: 0}}}");
  CHECK(error_of(drag_case("environment: {atmosphere: nrlmsise00, space_weather: {jb2008: default}}\n")) ==
        "x.yaml:7:63: environment.space_weather.jb2008: value 'default' is given for atmosphere nrlmsise00: expected "
        "space_weather: {jb2008: ...} only with atmosphere: jb2008");
  CHECK_THAT(error_of(drag_case("environment: {atmosphere: us1976, space_weather: {jb2008: default}}\n")),
             Contains("which uses no space weather") && Contains("{jb2008: ...} only with atmosphere: jb2008"));
  CHECK_THAT(error_of(drag_case(jb + "{jb2008: current}\n")),
             StartsWith("x.yaml:9:27: environment.space_weather.jb2008: value 'current' is not default: expected "
                        "{jb2008: default}"));
  CHECK_THAT(error_of(drag_case(jb + "{jb2008: {solfsmy: a.txt, dtc: b.txt}}\n")),
             StartsWith("x.yaml:9:44: environment.space_weather.jb2008.dtc:"));
  CHECK(error_of(drag_case(jb + "{jb2008: {constant: {f10: 150, s10: 1, m10: 1, y10: 1}, dtcfile: b.txt}}\n")) ==
        "x.yaml:9:83: environment.space_weather.jb2008.dtcfile: value 'b.txt' is given with constant (at "
        "x.yaml:9:38): expected either the files or constant indices");
  CHECK(error_of(drag_case(jb + "{jb2008: {constant: {f10: 150}}}\n")) ==
        "x.yaml:9:38: environment.space_weather.jb2008.constant: missing required key 's10': expected S10.7 (EUV "
        "26-34 nm) [sfu] in (0, 1000], e.g. 150");
  CHECK(error_of(drag_case(jb + "{jb2008: {constant: {f10: 150, s10: 1, m10: 1, y10: 0}}}\n")) ==
        "x.yaml:9:70: environment.space_weather.jb2008.constant.y10: value '0' is out of range: expected a solar flux "
        "index in (0, 1000] sfu, e.g. 150");
  CHECK(error_of(drag_case(jb + "{jb2008: {constant: {f10: 150, s10: 1, m10: 1, y10: 1, dstdtc: -3}}}\n")) ==
        "x.yaml:9:81: environment.space_weather.jb2008.constant.dstdtc: value '-3' is out of range: expected a dTc in "
        "[0, 1000] K, e.g. 0 (quiet) or 270 (a storm)");
  CHECK_THAT(error_of(drag_case(jb + "{file: default, jb2008: default}\n")),
             StartsWith("x.yaml:9:42: environment.space_weather.jb2008: a second space-weather source "
                        "(environment.space_weather.file is given at x.yaml:9:25)"));
  CHECK_THAT(error_of(drag_case(jb + "{jb2008: default, ap: 15}\n")),
             Contains("environment.space_weather.ap: value '15' is given with jb2008: expected ap only with monthly_f107"));
  // An analysis reading F10.7 and Ap needs a CSSI source: the JB2008 form is refused with it.
  CHECK_THAT(error_of("name: test\nepoch: 2005-01-01T00:00:00Z\norbit:\n"
                      "  circular: {altitude: 500 km, inclination: 98 deg}\n"
                      "environment: {atmosphere: jb2008, space_weather: {jb2008: default}}\n"
                      "analyses: [propagate, debris]\n"),
             StartsWith("x.yaml:5:59: environment.space_weather.jb2008: value 'default' is given with an analysis "
                        "that reads F10.7 and Ap from space_weather (atomic_oxygen, debris): expected a CSSI source"));
}

TEST_CASE("environment: JB2008 settings built in code are validated", "[io][validate][environment][jb2008]") {
  case_settings s = load_case_text(drag_case("environment: {atmosphere: jb2008}\n"), "x.yaml");
  s.environment.space_weather.kind = source::jb2008;
  CHECK_NOTHROW(s.validate());
  s.environment.space_weather.jb2008_solfsmy.clear();
  CHECK_THROWS_WITH(s.validate(), Contains("environment.space_weather.jb2008.solfsmy: value '' is empty"));
  s.environment.space_weather.jb2008_solfsmy = "default";
  jb2008_indices c;
  c.f10 = c.f10b = c.s10 = c.s10b = c.m10 = c.m10b = c.y10 = c.y10b = 150.0;
  c.m10b = 0.0;
  s.environment.space_weather.jb2008_constant = c;
  CHECK_THROWS_WITH(s.validate(), Contains("environment.space_weather.jb2008.constant.m10b: value 0 sfu is out of range"));
  s.environment.space_weather.jb2008_constant->m10b = 150.0;
  s.environment.space_weather.jb2008_constant->dstdtc = 2000.0;
  CHECK_THROWS_WITH(s.validate(), Contains("environment.space_weather.jb2008.constant.dstdtc: value 2000 K is out of range"));
  s.environment.space_weather.jb2008_constant->dstdtc = 0.0;
  CHECK_NOTHROW(s.validate());
  case_settings with_debris = load_case_text("name: test\nepoch: 2005-01-01T00:00:00Z\norbit:\n"
                                             "  circular: {altitude: 500 km, inclination: 98 deg}\n"
                                             "environment: {atmosphere: jb2008}\nanalyses: [propagate, debris]\n",
                                             "x.yaml");
  with_debris.environment.space_weather = s.environment.space_weather;
  CHECK_THROWS_WITH(with_debris.validate(), Contains("environment.space_weather.jb2008: value {...} is given with "
                                                     "analyses[1] debris, which reads F10.7 and Ap"));
  s.environment.atmosphere.model = atmosphere_kind::nrlmsise00;
  CHECK_THROWS_WITH(s.validate(), "x.yaml:7:27: environment.space_weather.jb2008: value {...} is given for atmosphere "
                                  "nrlmsise00: expected space_weather: {jb2008: ...} only with atmosphere: jb2008");
}
