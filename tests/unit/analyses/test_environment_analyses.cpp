// The environment analyses built in code (the Python and C++ route): sections, the debris ->
// impacts hand-over through the context, settings validation, and run-time errors naming the
// analysis.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "satforge/analyses/environment_analyses.hpp"
#include "satforge/analyses/analysis_registry.hpp"
#include "satforge/analyses/run_case.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/environment/debris.hpp"
#include "satforge/environment/meteoroids.hpp"

using namespace satforge;

namespace {

case_settings environment_case() {
  case_settings c;
  c.name = "environment analyses";
  c.start = epoch::parse("2005-06-01T00:00:00Z");
  c.orbit.kind = orbit_settings::form::circular;
  c.orbit.altitude = 500e3;
  c.orbit.inclination = 51.6 * deg;
  c.propagation.duration = 86400.0;
  c.environment.atmosphere.model = atmosphere_kind::nrlmsise00;
  c.environment.space_weather.kind = space_weather_settings::source::constant;
  c.environment.space_weather.f107 = 100.0;
  c.environment.space_weather.f107a = 100.0;
  c.environment.space_weather.ap = 15.0;
  return c;
}

void add(case_settings& c, const std::string& type, analysis_parameters p) {
  analysis_settings a;
  REQUIRE(analysis_name(p) == type);  // the registry names the settings type
  a.parameters = std::move(p);
  c.analyses.push_back(std::move(a));
}

const report_scalar& find_scalar(const report_section& s, const std::string& name) {
  for (const report_scalar& x : s.scalars) {
    if (x.name == name) return x;
  }
  FAIL("no scalar " << name);
  throw std::logic_error(name);
}

}  // namespace

TEST_CASE("the environment analyses run in order and hand the debris model to impacts", "[analyses][environment]") {
  case_settings c = environment_case();
  atomic_oxygen_analysis_settings ao;
  ao.step = 300.0;
  add(c, "atomic_oxygen", ao);
  add(c, "meteoroids", meteoroids_analysis_settings{});
  debris_analysis_settings debris;
  debris.solar_flux = 120.0;  // given: the constant indices would also answer (mean of 2004 = 100)
  add(c, "debris", debris);
  impacts_analysis_settings impacts;
  impacts.particles.push_back({"p", 1e-8, 0.0, 0.0, 10e3});
  add(c, "impacts", impacts);
  const report r = run_case(c);
  REQUIRE(r.sections.size() == 4);
  const report_section& a = r.sections[0];
  CHECK(std::get<double>(find_scalar(a, "samples").value) == 288.0);
  CHECK(std::get<double>(find_scalar(a, "total erosion depth").value) ==
        Approx(std::get<double>(find_scalar(a, "total fluence").value) * 3e-24).epsilon(1e-12));
  // Meteoroids: the sections' factors are the library's at the orbit.
  const orbit_summary o = summarise_orbit(c);
  CHECK(o.altitude == Approx(500e3 + constants::earth_radius - constants::wgs84_a).epsilon(1e-9));
  const meteoroid_environment env = meteoroid_environment_at(o.altitude, o.speed);
  CHECK(std::get<double>(find_scalar(r.sections[1], "Earth shielding sf").value) == env.shielding_factor);
  // Debris: S given; impacts: N = (F_met(>m) + F_deb(>d)) A T with d from 2.5 g/cm^3.
  CHECK(std::get<double>(find_scalar(r.sections[2], "solar activity S").value) == 120.0);
  nasa91_inputs in;
  in.altitude = o.altitude;
  in.inclination = o.inclination;
  in.year = 2005;
  in.solar_flux = 120.0;
  const double d = sphere_diameter(1e-8, 2500.0);
  const double expected = (meteoroid_flux(env, 1e-8) + nasa91_flux(in, d)) * 1.0 * impacts.mission_duration;
  CHECK(std::get<double>(find_scalar(r.sections[3], "expected impacts (p)").value) == Approx(expected).epsilon(1e-12));
  CHECK(std::get<double>(find_scalar(r.sections[3], "P(no impact) (p)").value) == Approx(std::exp(-expected)).epsilon(1e-12));
  CHECK(std::get<double>(find_scalar(r.sections[3], "kinetic energy (p)").value) == Approx(0.5).epsilon(1e-14));
}

TEST_CASE("environment analysis settings are validated, run-time errors name the analysis", "[analyses][environment]") {
  case_settings c = environment_case();
  atomic_oxygen_analysis_settings ao;
  // An unknown surface cannot be set (an enum): its one name table names it where it is parsed.
  CHECK_THROWS_WITH(surface_facing_names.parse("sideways", "atomic_oxygen.surface"),
                    Catch::Contains("atomic_oxygen.surface") && Catch::Contains("sideways") && Catch::Contains("ram"));
  ao.normal = vec3::Zero();
  add(c, "atomic_oxygen", ao);
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("atomic_oxygen.normal") && Catch::Contains("is not a direction"));
  c.analyses.clear();
  ao = {};
  ao.material = "unobtainium";
  add(c, "atomic_oxygen", ao);
  CHECK_THROWS_WITH(run_case(c), Catch::Contains("atomic_oxygen.material") && Catch::Contains("kapton_h"));
  c.analyses.clear();
  impacts_analysis_settings im;
  im.particles.push_back({"nothing", 0.0, 0.0, 0.0, 10e3});
  add(c, "impacts", im);
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("neither a mass nor a diameter"));
  c.analyses.clear();
  debris_analysis_settings debris;
  debris.year = 2009;  // inclination 51.6 deg is fine; altitude too; S from the constant indices
  add(c, "debris", debris);
  CHECK(std::get<double>(find_scalar(run_case(c).sections[0], "solar activity S").value) == Approx(100.0).epsilon(1e-12));
  c.orbit.inclination = 0.0;  // below the NASA-91 table without the clamp
  CHECK_THROWS_WITH(run_case(c), Catch::Contains("debris") && Catch::Contains("clamp_low_inclination"));
}

TEST_CASE("atomic_oxygen reads the case's one trajectory: numerical with drag decays, point mass equals Kepler",
          "[analyses][environment][trajectory]") {
  // A low orbit over two days so that drag matters: 250 km, a 100 kg, 1 m^2 cannonball (m/(Cd A)
  // = 45 kg/m^2). The atomic-oxygen exposure is integrated along whatever trajectory the case's
  // propagator gives.
  case_settings c = environment_case();
  c.orbit.altitude = 250e3;
  c.propagation.duration = 2 * 86400.0;
  c.propagation.step = 600.0;
  atomic_oxygen_analysis_settings ao;
  ao.step = 60.0;
  add(c, "atomic_oxygen", ao);
  const auto fluence = [](const report& r) { return std::get<double>(find_scalar(r.sections.at(0), "total fluence").value); };

  const report kepler = run_case(c);
  CHECK_THAT(kepler.sections.at(0).notes.at(0), Catch::Contains("kepler (two-body"));

  // Point mass only (numerical, no perturbation): the same orbit as Kepler, so the same fluence.
  // Expected: equal within the integrator's error: at the position tolerance 1e-5 m the two
  // trajectories agree to millimetres after two days, far inside the density's 40 km scale height
  // (measured: 6e-13 relative in the fluence).
  case_settings point_mass = c;
  point_mass.propagation.propagator = propagator_kind::numerical;
  point_mass.forces.gravity.model = gravity_model_kind::point_mass;
  const report two_body_numerical = run_case(point_mass);
  CHECK_THAT(two_body_numerical.sections.at(0).notes.at(0), Catch::Contains("numerical (CVODE Adams"));
  CHECK(fluence(two_body_numerical) == Approx(fluence(kepler)).epsilon(1e-9));

  // With drag the orbit decays (about -6 km/day at 250 km for this ballistic coefficient:
  // da/dt = -rho v a Cd A / m (circular orbit, King-Hele, Satellite Orbits in an Atmosphere, 1987,
  // eq. 2.31 in this form) at rho ~ 6e-11 kg/m^3), so the satellite sees denser oxygen: the
  // fluence grows, by far more than the 1e-9 agreement above (measured: +9.1 %).
  case_settings drag = point_mass;
  drag.forces.drag.enabled = true;
  drag.spacecraft.mass = 100.0;
  drag.spacecraft.drag_area = 1.0;
  drag.spacecraft.drag_coefficient = 2.2;
  const report decaying = run_case(drag);
  CHECK(fluence(decaying) > fluence(kepler) * 1.03);
  CHECK_THAT(decaying.sections.at(0).notes.at(0), Catch::Contains("numerical (CVODE Adams"));
}
