// The analyses layer: initial states from every orbit form, and the propagate analysis.
#include <catch2/catch.hpp>

#include "report_lookup.hpp"

#include <cmath>

#include "satforge/analyses/initial_state.hpp"
#include "satforge/analyses/run_case.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"

using namespace satforge;
using namespace satforge::test;

namespace {
case_settings demo_case() {
  case_settings c;
  c.name = "unit test";
  c.start = epoch::parse("2005-01-01T00:00:00Z");
  c.orbit.kind = orbit_settings::form::keplerian;
  c.orbit.semi_major_axis = 7000e3;
  c.orbit.eccentricity = 0.01;
  c.orbit.inclination = 51.6 * deg;
  c.propagation.duration = 3 * 3600.0 + 30.0;  // not a multiple of the step: last row at the end
  c.propagation.step = 600.0;
  analysis_settings a;
  a.parameters = propagate_analysis_settings{{frame_id::gcrf, frame_id::itrf}, true, true};
  c.analyses.push_back(a);
  return c;
}

}  // namespace

TEST_CASE("circular orbit settings give r = R + h and the circular speed") {
  orbit_settings o;
  o.kind = orbit_settings::form::circular;
  o.altitude = 400e3;
  o.inclination = 0.0;
  const cartesian_state s = initial_state_gcrf(o, epoch());
  const double r = constants::earth_radius + 400e3;
  CHECK(s.r.norm() == Approx(r).epsilon(1e-14));
  // circular speed sqrt(GM / r) (two-body vis-viva with a = r)
  CHECK(s.v.norm() == Approx(std::sqrt(constants::earth_gm / r)).epsilon(1e-14));
  CHECK(std::abs(s.r.dot(s.v)) < 1e-6 * r * s.v.norm());
}

TEST_CASE("an EME2000 Cartesian state is rotated into GCRF by the frame bias") {
  orbit_settings o;
  o.kind = orbit_settings::form::cartesian;
  o.position = vec3(7000e3, 0, 0);
  o.velocity = vec3(0, 7.5e3, 0);
  o.frame = frame_id::eme2000;
  const cartesian_state s = initial_state_gcrf(o, epoch::parse("2005-01-01T00:00:00Z"));
  const double shift = (s.r - o.position).norm();
  // IERS frame bias: ~23 mas at most, i.e. below 7000 km x 23 mas = 0.78 m (IERS TN 36, 5.5.1)
  CHECK(shift > 0.05);
  CHECK(shift < 0.8);
  CHECK(s.r.norm() == Approx(7000e3).epsilon(1e-15));
}

TEST_CASE("propagate analysis: grid, tables and conservation") {
  const case_settings c = demo_case();
  const report rep = run_case(c);
  REQUIRE(rep.sections.size() == 1);
  const report_section& s = rep.sections.front();
  CHECK(number(s, "semi-major axis") == Approx(7000.0).epsilon(1e-12));
  CHECK(number(s, "eccentricity") == Approx(0.01).epsilon(1e-12));
  CHECK(number(s, "inclination") == Approx(51.6).epsilon(1e-12));
  // Kepler's third law T = 2 pi sqrt(a^3 / GM), in minutes
  CHECK(number(s, "orbital period") == Approx(two_pi * std::sqrt(std::pow(7000e3, 3) / constants::earth_gm) / 60).epsilon(1e-12));
  CHECK(number(s, "max relative energy drift") < 1e-12);
  CHECK(number(s, "max relative angular momentum drift") < 1e-12);

  const report_table& gcrf = table(s, "state_gcrf");
  REQUIRE(gcrf.rows.size() == 20);  // 0, 600, ..., 10800 s and 10830 s
  CHECK(std::get<double>(gcrf.rows.back().front()) == 10830.0);
  CHECK(std::get<std::string>(gcrf.rows.back()[1]) == "2005-01-01T03:00:30.000Z");
  const report_table& itrf = table(s, "state_itrf");
  REQUIRE(itrf.rows.size() == gcrf.rows.size());
  // Earth rotation preserves the radius: |r| equal in both frames (km)
  for (std::size_t k = 0; k < gcrf.rows.size(); ++k) {
    auto norm = [](const std::vector<report_value>& row) {
      return std::sqrt(std::pow(std::get<double>(row[2]), 2) + std::pow(std::get<double>(row[3]), 2) +
                       std::pow(std::get<double>(row[4]), 2));
    };
    CHECK(norm(itrf.rows[k]) == Approx(norm(gcrf.rows[k])).epsilon(1e-13));
  }
  const report_table& geo = table(s, "geodetic");
  for (const auto& row : geo.rows) {
    // |latitude| <= inclination (geocentric latitude bound; geodetic adds < 0.2 deg)
    CHECK(std::abs(std::get<double>(row[1])) < 51.6 + 0.2);
  }
  const report_table& el = table(s, "elements");
  for (const auto& row : el.rows) CHECK(std::get<double>(row[1]) == Approx(7000.0).epsilon(1e-11));
}

TEST_CASE("run_case rejects invalid settings") {
  case_settings c = demo_case();
  c.propagation.step = -1.0;
  CHECK_THROWS_AS(run_case(c), invalid_input);
}
