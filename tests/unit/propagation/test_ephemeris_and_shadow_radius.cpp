// The propagation's ephemeris (forces.ephemeris: de421 | analytic | {file: ...}) and the Earth
// radius of its eclipse events. Expected values: a byte copy of the shipped DE421 extract gives
// the same Sun and Moon to the bit; the eclipse-time shift of a larger Earth follows from the
// shadow geometry (b = asin(R / r), bodies/shadow.hpp) and the rate of the event function.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "satforge/bodies/jpl_ephemeris.hpp"
#include "satforge/bodies/shadow.hpp"
#include "satforge/core/constants.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/elements/keplerian.hpp"
#include "satforge/forces/gravity_terms.hpp"
#include "satforge/propagation/kepler_propagator.hpp"
#include "satforge/propagation/orbit_events.hpp"

using namespace satforge;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const epoch start = epoch::parse("2023-03-21T00:00:00Z");

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const invalid_input& e) {
    return e.what();
  }
  return "(no error)";
}

/// A folder of its own under the system's temporary directory.
std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("satforge_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

vec3 sun_of(environment_provider& env, const epoch& t) {
  eval_context c;
  c.at = t;
  env.fill(c, needs_sun | needs_moon);
  return c.sun_gcrf;
}

}  // namespace

TEST_CASE("ephemeris settings: names and files", "[propagation][ephemeris]") {
  CHECK(ephemeris_from_text("de421").source == ephemeris_source::de421);
  CHECK(ephemeris_from_text("analytic").source == ephemeris_source::analytic);
  const ephemeris_settings file = ephemeris_from_text("eph/de440_2020_2030.bsp");
  CHECK(file.source == ephemeris_source::file);
  CHECK(file.file == "eph/de440_2020_2030.bsp");
  CHECK(describe_ephemeris(file) == "JPL SPK file eph/de440_2020_2030.bsp");
  CHECK_THAT(describe_ephemeris({}), StartsWith("JPL DE421"));
  // ephemeris_text is the inverse of ephemeris_from_text (Python's ForceSettings.ephemeris)
  for (const char* text : {"de421", "analytic", "eph/de440_2020_2030.bsp"}) CHECK(ephemeris_text(ephemeris_from_text(text)) == text);
}

TEST_CASE("ephemeris: a user SPK file in the shipped format gives its Sun and Moon", "[propagation][ephemeris]") {
  // A byte copy of the shipped extract under another name: the same records, the same positions.
  const std::filesystem::path copy = scratch("ephemeris") / "copy_of_de421.bsp";
  std::filesystem::copy_file(jpl_ephemeris::default_path(), copy, std::filesystem::copy_options::overwrite_existing);
  ephemeris_settings user;
  user.source = ephemeris_source::file;
  user.file = copy.string();
  environment_provider shipped = make_environment(eop_table{}, ephemeris_settings{});
  environment_provider from_file = make_environment(eop_table{}, user);
  environment_provider analytic = make_environment(eop_table{}, ephemeris_from_text("analytic"));
  for (double days : {0.0, 0.37, 100.5, 3650.25}) {
    const epoch t = start + days * 86400.0;
    eval_context a, b;
    a.at = b.at = t;
    shipped.fill(a, needs_sun | needs_moon);
    from_file.fill(b, needs_sun | needs_moon);
    CHECK(a.sun_gcrf == b.sun_gcrf);
    CHECK(a.moon_gcrf == b.moon_gcrf);
    // and the analytic series is another Sun (worst 0.6' and 8e-5 in distance, analytic_ephemeris.hpp)
    CHECK((sun_of(analytic, t) - a.sun_gcrf).norm() > 1e3);
  }
  // Coverage: the span is checked only when the force model uses the Sun or the Moon.
  user.where = input_location{"x.yaml", 7, 3, "forces.ephemeris"};
  const epoch late = epoch::parse("2060-01-01T00:00:00Z");
  CHECK_NOTHROW(make_environment(eop_table{}, user, needs_earth_orientation, late, late + 86400.0));
  CHECK_NOTHROW(make_environment(eop_table{}, user, needs_sun, start, start + 86400.0));
  const std::string late_error = error_of([&] { make_environment(eop_table{}, user, needs_moon, late, late + 86400.0); });
  CHECK_THAT(late_error, StartsWith("x.yaml:7:3: forces.ephemeris: SPK file '" + copy.string() + "' gives the Sun and Moon from "));
  CHECK_THAT(late_error, Contains("not over the propagation (2060-01-01T00:00:00Z to 2060-01-02T00:00:00Z)"));
  CHECK_THAT(late_error, Contains("expected an ephemeris covering the propagation"));
  // The analytic series has no span.
  CHECK_NOTHROW(make_environment(eop_table{}, ephemeris_from_text("analytic"), needs_sun, late, late + 86400.0));
}

TEST_CASE("ephemeris: unreadable files name the setting and the file", "[propagation][ephemeris][errors]") {
  ephemeris_settings user;
  user.source = ephemeris_source::file;
  user.where = input_location{"x.yaml", 7, 3, "forces.ephemeris"};
  user.file = (scratch("ephemeris") / "no_such_file.bsp").string();
  std::string e = error_of([&] { make_environment(eop_table{}, user); });
  CHECK_THAT(e, StartsWith("x.yaml:7:3: forces.ephemeris: jpl_ephemeris: cannot open SPK file '" + user.file + "'"));
  CHECK_THAT(e, Contains("expected de421"));
  const std::filesystem::path text = scratch("ephemeris") / "not_an_spk.bsp";
  std::ofstream(text) << "this is not a DAF file\n";
  user.file = text.string();
  e = error_of([&] { make_environment(eop_table{}, user); });
  CHECK_THAT(e, StartsWith("x.yaml:7:3: forces.ephemeris: jpl_ephemeris: SPK file '" + user.file + "'"));
  // Built in code (no location): the key alone.
  user.where = {};
  CHECK_THAT(error_of([&] { make_environment(eop_table{}, user); }), StartsWith("ephemeris: jpl_ephemeris:"));
  CHECK_THAT(error_of([&] { make_environment(eop_table{}, ephemeris_source::file); }), StartsWith("ephemeris: source file without a path"));
}

TEST_CASE("eclipse events: a larger Earth moves entry earlier and exit later, as the shadow geometry says",
          "[propagation][events][shadow]") {
  // Two-body motion (so that the Kepler propagator gives the rate of g around each event) of the
  // 500 km, i = 97.4 deg reference orbit of tests/data/orekit, which is eclipsed every revolution.
  const double gm = constants::egm96_gm;
  const cartesian_state s0 =
      keplerian_to_cartesian(keplerian_elements::from_semi_major_axis(6878137.0, 0.001, 97.4 * deg, 30 * deg, 90 * deg, 0.0), gm);
  force_model_set forces;
  forces.add(point_mass_term{gm});
  environment_provider env = make_environment(eop_table{}, ephemeris_settings{});
  auto sun = [env](const epoch& t) mutable { return sun_of(env, t); };
  const double r0 = constants::earth_radius, r1 = constants::wgs84_a;  // EGM96's and Orekit's spheres
  orbit_event small = eclipse_event(true, sun, event_direction::both, r0);
  orbit_event large = eclipse_event(true, sun, event_direction::both, r1);
  large.name = "umbra (6378137 m)";
  numerical_propagator<force_model_set> propagator(forces, {}, make_environment(eop_table{}, ephemeris_settings{}));
  const numerical_propagation_result result = propagator.propagate(start, s0, 100.0, {0.0, 3.0 * 5700.0}, {small, large});
  int compared = 0;
  double worst_shift = 0.0;
  for (const orbit_event_occurrence& e0 : result.events) {
    if (e0.name != "umbra") continue;
    const orbit_event_occurrence* e1 = nullptr;
    for (const orbit_event_occurrence& e : result.events)
      if (e.name == large.name && e.increasing == e0.increasing && std::abs(e.t - e0.t) < 1.0) e1 = &e;
    REQUIRE(e1 != nullptr);
    // At the R0 event c - b0 + a = 0, so the R1 function is g1 = -(b1 - b0) there, with
    // b = asin(R / |r|) (M&G eq. 3.83): the crossing moves by dt = (b1 - b0) / (dg1/dt).
    const double rn = e0.state_gcrf.r.norm();
    const double db = std::asin(r1 / rn) - std::asin(r0 / rn);
    const kepler_propagator orbit(e0.state_gcrf, 0.0, gm);
    const double h = 0.5;
    const double rate = (umbra_g(orbit.state_at(h).r, sun(e0.at + h), r1) - umbra_g(orbit.state_at(-h).r, sun(e0.at - h), r1)) / (2 * h);
    const double expected = db / rate;
    const double shift = e1->t - e0.t;
    CHECK(shift == Approx(expected).epsilon(1e-4).margin(1e-9));
    CHECK((e0.increasing ? shift > 0.0 : shift < 0.0));  // exit later, entry earlier
    worst_shift = std::max(worst_shift, std::abs(shift));
    ++compared;
  }
  CHECK(compared >= 4);  // three revolutions: at least two entries and two exits
  // The figure: 0.24 ms between 6378136.3 m and Orekit's 6378137 m.
  WARN("umbra entry/exit shift, Earth radius 6378137 m instead of 6378136.3 m (500 km, beta small): up to "
       << worst_shift * 1e3 << " ms");
  CHECK(worst_shift > 1e-4);
  CHECK(worst_shift < 1e-3);
  CHECK_THROWS_AS(eclipse_event(true, sun, event_direction::both, -1.0), invalid_input);
}
