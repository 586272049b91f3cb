// Harris-Priester drag takes the Sun from the propagation's ephemeris (drag.hpp,
// harris_priester.hpp). Independent value: Orekit 13.1.9's Sun (JPL DE440,
// tests/data/orekit/sun_moon_positions.csv, every 6 h of 2023), which Orekit's HarrisPriester
// model uses for its bulge. The same density model evaluated with that Sun, with the
// propagation's DE421 Sun and with the standalone model's analytic Sun shows what the ephemeris
// changes: DE421 against DE440 is far below the model's table precision; the analytic series,
// used before this change, is ~1e-4 away.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "reference_csv.hpp"
#include "satforge/atmosphere/harris_priester.hpp"
#include "satforge/core/math.hpp"
#include "satforge/frames/earth_orientation_cache.hpp"
#include "satforge/frames/geodetic.hpp"
#include "satforge/propagation/numerical_propagator.hpp"

using namespace satforge;

TEST_CASE("Harris-Priester with the propagation's DE421 Sun matches the density with Orekit's DE440 Sun",
          "[validation][atmosphere][harris_priester]") {
  const auto rows = testing::read_reference_rows(std::string(SATFORGE_SOURCE_DIR) + "/tests/data/orekit/sun_moon_positions.csv", 8);
  REQUIRE(rows.size() == 1461);
  const epoch first = epoch::parse("2023-01-01T00:00:00Z");
  const harris_priester_atmosphere model(harris_priester_atmosphere::default_exponent);
  environment_provider de421 = make_environment(eop_table{}, ephemeris_settings{});
  double worst_de421 = 0.0, worst_analytic = 0.0, worst_sun = 0.0;
  for (std::size_t k = 0; k < rows.size(); k += 4) {  // daily
    const epoch t = first + std::stod(rows[k][0]);
    const vec3 sun_orekit(std::stod(rows[k][2]), std::stod(rows[k][3]), std::stod(rows[k][4]));
    eval_context c;
    c.at = t;
    de421.fill(c, needs_earth_orientation | needs_sun);
    const mat3& to_itrf = c.gcrf_to_itrf;  // zero EOP, as the standalone model's own rotation
    worst_sun = std::max(worst_sun, (c.sun_gcrf - sun_orekit).norm());
    // 36 points at 500 km geodetic, 10 deg apart in longitude, on the latitudes +-30 and 0 deg:
    // near, across and away from the bulge.
    for (int i = 0; i < 36; ++i) {
      for (double lat : {-30.0, 0.0, 30.0}) {
        const vec3 r_itrf = geodetic_to_itrf({lat * deg, i * 10.0 * deg, 500e3});
        const double reference = model.density_with_sun(r_itrf, to_itrf * sun_orekit);
        worst_de421 = std::max(worst_de421, std::abs(model.density(t, r_itrf, to_itrf * c.sun_gcrf) / reference - 1.0));
        worst_analytic = std::max(worst_analytic, std::abs(model.density(t, r_itrf) / reference - 1.0));
      }
    }
  }
  WARN("Harris-Priester 500 km, 2023 daily: density with the DE421 Sun vs Orekit's DE440 Sun, worst " << worst_de421
       << "; the analytic Sun (the standalone model) vs Orekit's, worst " << worst_analytic << "; the DE421 and DE440 Suns "
       << "differ by up to " << worst_sun << " m");
  CHECK(worst_de421 < 1e-7);  // measured 1.4e-9
  CHECK(worst_analytic > 1e-5);  // measured 1.6e-4 (the series' 0.6' in direction)
  CHECK(worst_analytic < 3e-4);
}
