// The lifetime Monte Carlo: the exact 1/B scaling of an exponential-atmosphere decay for every
// sample, its quantiles, independence of the thread count, the solar-activity percentile, bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"
#include "satforge/operations/lifetime_monte_carlo.hpp"

using namespace satforge;

namespace {

/// 300 km circular, equatorial, point mass and drag in one exponential layer (Vallado 4th ed.
/// Table 8-4, the 300 km band), 1 kg, Cd 2.2, 0.01 m^2.
lifetime_case exponential_case() {
  lifetime_case c;
  c.forces.gravity = {gravity_model_kind::point_mass, 0, 0};
  c.forces.drag.enabled = true;
  c.spacecraft = {1.0, 0.01, 2.2, 0.01, 1.3};
  c.atmosphere.model = atmosphere_kind::simple_exponential;
  c.atmosphere.rho0 = 2.418e-11;
  c.atmosphere.h0 = 300e3;
  c.atmosphere.scale_height = 53.628e3;
  c.start = epoch::parse("2023-03-21T00:00:00Z");
  c.mean = averaged_elements::from_keplerian(
      keplerian_elements::from_semi_major_axis(constants::wgs84_a + 300e3, 0.0, 0.0, 0.0, 0.0, 0.0));
  return c;
}

lifetime_monte_carlo_settings short_runs(int samples, unsigned threads) {
  lifetime_monte_carlo_settings s;
  s.samples = samples;
  s.threads = threads;
  s.cap = 365.0 * 86400.0;
  return s;
}

}  // namespace

TEST_CASE("lifetime Monte Carlo: every sample obeys the exact 1/B law of a circular decay", "[operations][lifetime]") {
  // In an exponential atmosphere da/dt = -rho(a) B sqrt(mu a) F (King-Hele, circular orbit): the
  // time from a0 to the stop is proportional to 1/B, B = Cd A / m, for any rho(a).
  lifetime_dispersions d;
  d.drag_coefficient = 0.1;
  d.drag_area = 0.05;
  d.mass = 0.02;
  const lifetime_distribution r = run_lifetime_monte_carlo(exponential_case(), d, short_runs(64, 2));
  const lifetime_distribution nominal = run_lifetime_monte_carlo(exponential_case(), {}, short_runs(1, 1));
  REQUIRE(nominal.reentered == 1);
  const double t0_b0 = nominal.samples[0].lifetime * 2.2 * 0.01 / 1.0;
  REQUIRE(r.reentered == 64);
  std::vector<double> inverse_b;
  for (const lifetime_sample& s : r.samples) {
    const double b = s.drag_coefficient * s.drag_area / s.mass;
    // the default (lifetime) tolerances give each lifetime to ~2e-4 (test_averaged_propagator.cpp)
    CHECK(s.lifetime * b == Approx(t0_b0).epsilon(5e-4));
    inverse_b.push_back(1.0 / b);
  }
  // Quantiles of T = (T0 B0) / B are those of 1/B scaled (a monotone map; linear interpolation
  // between order statistics keeps it to the spacing of neighbouring samples).
  CHECK(r.median == Approx(t0_b0 * quantile(inverse_b, 0.5)).epsilon(2e-3));
  CHECK(r.p5 == Approx(t0_b0 * quantile(inverse_b, 0.05)).epsilon(2e-3));
  CHECK(r.p95 == Approx(t0_b0 * quantile(inverse_b, 0.95)).epsilon(2e-3));
  CHECK(r.p5 < r.median);
  CHECK(r.median < r.p95);
}

TEST_CASE("lifetime Monte Carlo: the samples do not depend on the number of threads", "[operations][lifetime]") {
  lifetime_dispersions d;
  d.drag_coefficient = 0.1;
  d.semi_major_axis = 2e3;
  d.eccentricity = 1e-4;
  const lifetime_distribution one = run_lifetime_monte_carlo(exponential_case(), d, short_runs(16, 1));
  const lifetime_distribution two = run_lifetime_monte_carlo(exponential_case(), d, short_runs(16, 2));
  for (std::size_t k = 0; k < 16; ++k) {
    CHECK(one.samples[k].drag_coefficient == two.samples[k].drag_coefficient);
    CHECK(one.samples[k].semi_major_axis == two.samples[k].semi_major_axis);
    CHECK(one.samples[k].lifetime == two.samples[k].lifetime);  // bit for bit
  }
  CHECK(one.median == two.median);
  // a different seed draws differently
  lifetime_monte_carlo_settings other = short_runs(16, 2);
  other.seed = 2;
  CHECK(run_lifetime_monte_carlo(exponential_case(), d, other).samples[0].drag_coefficient != one.samples[0].drag_coefficient);
}

TEST_CASE("lifetime Monte Carlo: a higher solar-activity percentile shortens the life", "[operations][lifetime]") {
  // NRLMSISE-00 in the percentile cycle of the shipped record: start where the file's monthly
  // predictions end (2041-10), so that the drawn percentile decides the indices.
  lifetime_case c = exponential_case();
  c.atmosphere.model = atmosphere_kind::nrlmsise00;
  c.scenario_table = std::make_shared<const space_weather_table>(space_weather_table::load_default());
  c.start = epoch::parse("2041-11-01T00:00:00Z");
  lifetime_dispersions d;
  d.percentile_low = 5.0;
  d.percentile_high = 95.0;
  const lifetime_distribution r = run_lifetime_monte_carlo(c, d, short_runs(6, 2));
  REQUIRE(r.reentered == 6);
  std::vector<lifetime_sample> by_percentile = r.samples;
  std::sort(by_percentile.begin(), by_percentile.end(),
            [](const lifetime_sample& a, const lifetime_sample& b) { return a.percentile < b.percentile; });
  for (std::size_t k = 1; k < by_percentile.size(); ++k) {
    CHECK(by_percentile[k].percentile >= 5.0);
    CHECK(by_percentile[k].percentile <= 95.0);
    CHECK(by_percentile[k].lifetime <= by_percentile[k - 1].lifetime);
  }
}

TEST_CASE("lifetime Monte Carlo: bad input", "[operations][lifetime]") {
  lifetime_dispersions d;
  d.drag_coefficient = -0.1;
  CHECK_THROWS_WITH(run_lifetime_monte_carlo(exponential_case(), d, short_runs(4, 1)), Catch::Contains("negative"));
  d.drag_coefficient = 0.4;
  CHECK_THROWS_WITH(run_lifetime_monte_carlo(exponential_case(), d, short_runs(4, 1)), Catch::Contains("1/3"));
  lifetime_dispersions p;
  p.percentile_low = 60.0;
  p.percentile_high = 40.0;
  CHECK_THROWS_WITH(run_lifetime_monte_carlo(exponential_case(), p, short_runs(4, 1)), Catch::Contains("low <= high"));
  CHECK_THROWS_WITH(run_lifetime_monte_carlo(exponential_case(), {}, short_runs(0, 1)), Catch::Contains("at least 1"));
  // a sample whose propagation fails names the sample: here the initial perigee under the stop
  lifetime_case low = exponential_case();
  low.mean.semi_major_axis = constants::wgs84_a + 100e3;
  CHECK_THROWS_WITH(run_lifetime_monte_carlo(low, {}, short_runs(2, 1)),
                    Catch::Contains("sample 0 (Cd 2.2") && Catch::Contains("is not above the stop altitude"));
}
