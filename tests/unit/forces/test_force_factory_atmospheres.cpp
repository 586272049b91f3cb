// make_force_model builds drag with each atmosphere name, and the drag term's acceleration is
// -1/2 rho Cd A/m |v_rel| v_rel with rho from the same model built directly.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "satforge/atmosphere/exponential.hpp"
#include "satforge/atmosphere/us_standard_atmosphere_1976.hpp"
#include "satforge/atmosphere/harris_priester.hpp"
#include "satforge/atmosphere/nrlmsise00_atmosphere.hpp"
#include "satforge/atmosphere/space_weather.hpp"
#include "satforge/atmosphere/jb2008_atmosphere.hpp"
#include "satforge/bodies/analytic_ephemeris.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/forces/force_factory.hpp"
#include "satforge/frames/geodetic.hpp"
#include "satforge/frames/transforms.hpp"

using namespace satforge;

namespace {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// A 450 km test point (GCRF) and a LEO velocity at 2024-03-01 12:00 UTC.
eval_context test_context() {
  eval_context c;
  c.at = epoch::from_calendar(2024, 3, 1, 12, 0, 0.0);
  c.gcrf_to_itrf = gcrf_to_itrf_matrix(c.at);
  c.earth_rotation_rate = earth_angular_velocity();
  c.r = c.gcrf_to_itrf.transpose() * geodetic_to_itrf({20.0 * deg, 1.0, 450e3});
  c.v = vec3(-2000.0, 6000.0, 3600.0);
  c.mass = 80.0;
  c.sun_gcrf = sun_position_low_precision(c.at);  // Harris-Priester drag takes the context's Sun
  return c;
}

/// Checks the factory's drag term (index 1 after point-mass gravity) against rho.
void check_drag(const std::string& atmosphere, const force_settings& f, double rho, const atmosphere_settings& air,
                const space_weather_settings& space_weather = {}) {
  spacecraft_settings sc;
  sc.mass = 80.0;
  sc.drag_area = 1.2;
  sc.drag_coefficient = 2.3;
  const built_force_model built = make_force_model(f, sc, air, space_weather);
  REQUIRE(built.forces.size() == 2);
  INFO(atmosphere << ": " << built.description.back());
  const eval_context c = test_context();
  const vec3 pole = c.gcrf_to_itrf.row(2).transpose();
  const vec3 v_rel = c.v - c.earth_rotation_rate * pole.cross(c.r);
  const vec3 a = built.forces.term_acceleration(1, c);
  // a = -1/2 rho Cd A/m |v_rel| v_rel (Vallado 4th ed. eq. 8-25; Montenbruck & Gill eq. 3.97)
  const double expected = 0.5 * rho * 2.3 * 1.2 / 80.0 * v_rel.squaredNorm();
  CHECK(rel(a.norm(), expected) < 1e-9);
  CHECK(a.normalized().dot(-v_rel.normalized()) == Approx(1.0).epsilon(1e-14));
}

force_settings drag_on() {
  force_settings f;
  f.gravity.model = gravity_model_kind::point_mass;
  f.drag.enabled = true;
  return f;
}

atmosphere_settings air(const std::string& model) {
  atmosphere_settings a;
  a.model = atmosphere_kind_names.parse(model);
  return a;
}

space_weather_settings constant_indices(double f107, double f107a, double ap) {
  space_weather_settings w;
  w.kind = space_weather_settings::source::constant;
  w.f107 = f107;
  w.f107a = f107a;
  w.ap = ap;
  return w;
}

}  // namespace

TEST_CASE("force factory: drag with each atmosphere", "[forces][factory][atmosphere]") {
  const eval_context c = test_context();
  const vec3 r_itrf = c.gcrf_to_itrf * c.r;

  const force_settings f = drag_on();
  SECTION("exponential") {
    const double rho = vallado_exponential_atmosphere::density_at_height(450e3);
    check_drag("exponential", f, rho, air("exponential"));
  }
  SECTION("us1976") {
    const double rho = us_standard_atmosphere_1976().at_geometric_height(itrf_to_geodetic(r_itrf).height).density;
    check_drag("us1976", f, rho, air("us1976"));
  }
  SECTION("harris_priester, default and given exponent") {
    atmosphere_settings a = air("harris_priester");
    // The drag term's bulge is about the context's Sun (rotated with the context's orientation).
    const vec3 sun_itrf = c.gcrf_to_itrf * c.sun_gcrf;
    const double rho4 = harris_priester_atmosphere(4.0).density_with_sun(r_itrf, sun_itrf);
    // between the 440 and 460 km rows of M&G Table 3.8: 7.701e-13 .. 4.355e-12 kg/m^3
    CHECK(rho4 > 7.701e-13);
    CHECK(rho4 < 4.355e-12);
    check_drag("harris_priester", f, rho4, a);
    a.harris_priester_exponent = 6.0;
    check_drag("harris_priester n = 6", f, harris_priester_atmosphere(6.0).density_with_sun(r_itrf, sun_itrf), a);
    CHECK(make_force_model(f, {}, a).description.at(1).find("n = 6") != std::string::npos);
    a.harris_priester_exponent = -1.0;
    CHECK_THROWS_AS(make_force_model(f, {}, a), invalid_input);
  }
  SECTION("nrlmsise00 with constant indices") {
    const std::string dir = data_directory() + "/nrlmsise00";
    check_drag("nrlmsise00", f, nrlmsise00_atmosphere(dir, 150.0, 150.0, 15.0).density(c.at, r_itrf),
               air("nrlmsise00"), constant_indices(150.0, 150.0, 15.0));
    const double rho_low = nrlmsise00_atmosphere(dir, 80.0, 90.0, 4.0).density(c.at, r_itrf);
    CHECK(rho_low < nrlmsise00_atmosphere(dir, 150.0, 150.0, 15.0).density(c.at, r_itrf));
    check_drag("nrlmsise00 low activity", f, rho_low, air("nrlmsise00"), constant_indices(80.0, 90.0, 4.0));
    CHECK_THROWS_AS(make_force_model(f, {}, air("nrlmsise00"), constant_indices(0.0, 90.0, 4.0)), invalid_input);
  }
  SECTION("nrlmsise00 from the shipped file: indices of the date, 3-hourly Ap history") {
    const auto table = std::make_shared<const space_weather_file>(space_weather_table::load_default());
    const nrlmsise00_atmosphere direct(std::make_shared<const nrlmsise00>(data_directory() + "/nrlmsise00"), table, true);
    check_drag("nrlmsise00 file", f, direct.density(c.at, r_itrf), air("nrlmsise00"));
    CHECK(make_force_model(f, {}, air("nrlmsise00")).description.back().find("3-hourly Ap history") != std::string::npos);
  }
  SECTION("jb2008 with the shipped index files") {
    const double rho = jb2008_atmosphere::load_default().density(c.at, r_itrf);
    check_drag("jb2008", f, rho, air("jb2008"));
    CHECK(make_force_model(f, {}, air("jb2008")).description.back().find("JB2008") != std::string::npos);
  }
  SECTION("an unknown name lists the known ones") {
    try {
      make_force_model(f, {}, air("jacchia"));
      FAIL("expected invalid_input");
    } catch (const invalid_input& e) {
      const std::string m = e.what();
      CHECK(m.find("harris_priester") != std::string::npos);
      CHECK(m.find("nrlmsise00") != std::string::npos);
      CHECK(m.find("jb2008") != std::string::npos);
    }
  }
}
