// The `lifetime` case analysis: averaged and numerical re-entry of one case, the verdict against
// the rule, the history tables, and its input errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "report_lookup.hpp"
#include "satforge/analyses/run_case.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/quantile.hpp"
#include "satforge/io/case_loader.hpp"

using namespace satforge;
using namespace satforge::test;
using Catch::Matchers::Contains;

namespace {

/// 300 km circular at 51.6 deg, 1 kg with Cd A = 0.022 m^2 (HAUSAT-1's ballistic coefficient),
/// one exponential layer (Vallado 4th ed. Table 8-4, the 300 km band), J2 and drag, 60 days.
std::string decay_case(const std::string& analysis, const std::string& propagator = "numerical") {
  return "name: lifetime test\n"
         "epoch: 2023-03-21T00:00:00Z\n"
         "orbit: {circular: {altitude: 300 km, inclination: 51.6 deg}}\n"
         "spacecraft: {mass: 1 kg, drag_area: 0.01 m^2, drag_coefficient: 2.2}\n"
         "forces: {gravity: {model: zonal, degree: 2}, drag: true}\n"
         "environment: {atmosphere: simple_exponential, rho0: 2.418e-11 kg/m^3, h0: 300 km, scale_height: 53.628 km}\n"
         "propagation: {propagator: " + propagator + ", duration: 60 days, step: 1 day, eop: none}\n"
         "analyses:\n"
         "  - lifetime: " + analysis + "\n";
}

std::string error_of(const std::string& text) {
  try {
    load_case_text(text, "x.yaml").validate();
  } catch (const invalid_input& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("lifetime analysis: averaged and numerical re-entry of one case, and the verdict", "[analyses][lifetime]") {
  const report_section s = run_case(load_case_text(decay_case("{method: both, rule: 25 years}"), "x.yaml")).sections.front();
  const double averaged = number(s, "averaged: lifetime");
  const double numerical = number(s, "numerical: lifetime");
  // As the propagators' own comparison to re-entry (test_averaged_propagator.cpp: +1.18 to +1.31 %
  // with J2 and this layer), measured here +1.21 % (23.68 d against 23.39 d).
  CHECK(averaged / numerical == Approx(1.0125).epsilon(0.002));
  CHECK(number(s, "averaged minus numerical") == Approx(100.0 * (averaged / numerical - 1.0)).epsilon(1e-12));
  CHECK(text(s, "averaged: compliance") == "complies with the 25-year rule");
  CHECK(number(s, "numerical: margin") == Approx(25.0 - numerical).epsilon(1e-12));
  CHECK(text(s, "numerical: re-entry epoch") ==
        (epoch::parse("2023-03-21T00:00:00Z") + numerical * constants::julian_year).to_iso8601(time_scale::utc, 0));
  // The histories: every day (both methods) to the re-entry; the averaged one ends at 120 km mean
  // perigee altitude, the numerical one at 120 km geodetic (its mean perigee within the J2
  // short-period swing of it).
  const report_table& num = table(s, "lifetime_numerical");
  const report_table& avg = table(s, "lifetime_averaged");
  CHECK(num.rows.size() == static_cast<std::size_t>(std::floor(numerical * 365.25)) + 2);
  CHECK(avg.rows.size() == static_cast<std::size_t>(std::floor(averaged * 365.25)) + 2);
  CHECK(cell(avg, avg.rows.size() - 1, "mean perigee altitude") == Approx(120.0).margin(1e-3));
  CHECK(cell(num, num.rows.size() - 1, "mean perigee altitude") == Approx(120.0).margin(15.0));
  // The case's circular orbit is osculating; its mean eccentricity (J2's short-period terms, ~1e-3)
  // puts the mean perigee ~12 km lower.
  CHECK(cell(avg, 0, "mean perigee altitude") == Approx(300.0).margin(15.0));
  // density at the mean perigee: the layer's rho0 exp(-(h - 300 km) / H) at the row's height
  // (geodetic height at the perigee's latitude differs from the equatorial one by up to 13 km)
  CHECK(cell(avg, 0, "density at mean perigee") > 2.418e-11 * std::exp(-20.0 / 53.628));
  CHECK(cell(avg, 0, "density at mean perigee") < 2.418e-11 * std::exp(20.0 / 53.628));

  // A rule shorter than the life: the verdict turns.
  const report_section late = run_case(load_case_text(decay_case("{rule: 10 days}"), "x.yaml")).sections.front();
  CHECK(text(late, "compliance") == "does not comply with the 0.02738-year rule");
  CHECK(number(late, "margin") < 0.0);
  // A cap before the re-entry: no re-entry within it, no verdict of compliance.
  const report_section capped = run_case(load_case_text(decay_case("{max_duration: 10 days}"), "x.yaml")).sections.front();
  CHECK(text(capped, "lifetime") == "more than 0.02738 years (no re-entry within the cap)");
  CHECK(text(capped, "compliance") == "does not comply with the 25-year rule");
}

TEST_CASE("lifetime analysis: a Monte Carlo of the averaged lifetime", "[analyses][lifetime]") {
  const report_section s =
      run_case(load_case_text(decay_case("{monte_carlo: {samples: 8, drag_coefficient: 0.1, seed: 3}}"), "x.yaml"))
          .sections.front();
  const report_table& samples = table(s, "lifetime_monte_carlo");
  REQUIRE(samples.rows.size() == 8);
  std::vector<double> lifetimes;
  for (std::size_t k = 0; k < samples.rows.size(); ++k) {
    lifetimes.push_back(cell(samples, k, "lifetime"));
    // only Cd is dispersed: lifetime x Cd is the nominal's (the 1/B law, test_lifetime_monte_carlo.cpp)
    CHECK(cell(samples, k, "lifetime") * cell(samples, k, "drag coefficient") ==
          Approx(number(s, "lifetime") * 2.2).epsilon(1e-3));
  }
  CHECK(number(s, "Monte Carlo: median lifetime") == Approx(quantile(lifetimes, 0.5)).epsilon(1e-12));
  CHECK(number(s, "Monte Carlo: 5 % lifetime") == Approx(quantile(lifetimes, 0.05)).epsilon(1e-12));
  CHECK(number(s, "Monte Carlo: re-entered within the cap") == 8.0);
  CHECK(number(s, "Monte Carlo: complying") == 100.0);
  CHECK_THAT(error_of(decay_case("{monte_carlo: {samples: 8, percentile: [5, 95]}}")),
             Contains("analyses[0].lifetime.monte_carlo.percentile: value [5, 95] needs a solar-activity scenario"));
}

TEST_CASE("lifetime analysis: input errors name the key, the value and what is expected", "[analyses][lifetime]") {
  CHECK_THAT(error_of(decay_case("{stop_altitude: 400 km}")),
             Contains("x.yaml:9:5: analyses[0].lifetime.stop_altitude: value 400 km is not below the initial mean "
                      "perigee altitude"));
  std::string analytic = decay_case("{method: numerical}", "j2_secular");  // without the numerical-only sections
  for (const std::string section : {"spacecraft:", "forces:", "environment:"}) {
    const std::size_t at = analytic.find(section);
    analytic.erase(at, analytic.find('\n', at) + 1 - at);
  }
  CHECK_THAT(error_of(analytic),
             Contains("analyses[0].lifetime.method: value numerical needs the numerical propagator (propagation.propagator "
                      "is j2_secular)"));
  CHECK_THAT(error_of(decay_case("{method: numeric}")),
             Contains("value 'numeric' is not a lifetime method (did you mean 'numerical'?)"));
  CHECK_THAT(error_of(decay_case("{max_duration: 1 year, method: numerical}")),
             Contains("analyses[0].lifetime.max_duration: value 1 years is longer than propagation.duration"));
  CHECK_THAT(error_of(decay_case("{rule: -5 years}")), Contains("analyses[0].lifetime.rule: value -5 years is out of range"));
  std::string no_drag = decay_case("{}");
  no_drag.replace(no_drag.find("drag: true"), 10, "drag: false");
  CHECK_THAT(error_of(no_drag), Contains("forces.drag: value false leaves the orbit without decay"));
}
