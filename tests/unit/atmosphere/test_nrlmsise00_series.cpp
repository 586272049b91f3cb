// NRLMSISE-00 over many instants (nrlmsise00_series.hpp): prepared once per UTC day (or 3-hour
// interval of a provider's Ap history), the same numbers as one evaluation per point.
#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "satforge/atmosphere/nrlmsise00_indices.hpp"
#include "satforge/atmosphere/nrlmsise00_series.hpp"
#include "satforge/core/errors.hpp"
#include "satforge/core/math.hpp"

using namespace satforge;

namespace {

std::shared_ptr<const nrlmsise00> series_model() {
  static const auto m = std::make_shared<const nrlmsise00>(std::string(SATFORGE_SOURCE_DIR) + "/data/nrlmsise00");
  return m;
}

}  // namespace

TEST_CASE("nrlmsise00_series: constant indices, prepared once per UTC day", "[atmosphere][nrlmsise00]") {
  // 2024-06-20 0h UTC is day 172; points of that day and the next (day 173), out of order.
  const epoch start = epoch::from_calendar(2024, 6, 20, 0, 0, 0.0);
  nrlmsise00_series_inputs in;
  in.constant.f107 = 120.0;
  in.constant.f107a = 135.0;
  in.constant.ap = 22.0;
  nrlmsise00_series series(series_model(), start, in);
  const double seconds[] = {29000.0, 100000.0, 3600.0, 90000.0, 86399.0};
  for (double s : seconds) {
    const nrlmsise00_output got = series.at(s, 400e3, 60.0 * deg, -70.0 * deg, std::nan(""));
    // The independent path: the model prepared for this point alone (its UTC day of year and
    // seconds of that day), then evaluated there.
    nrlmsise00_conditions c = in.constant;
    c.day_of_year = s < 86400.0 ? 172 : 173;
    const nrlmsise00_point p{s < 86400.0 ? s : s - 86400.0, 400e3, 60.0 * deg, -70.0 * deg, std::nan("")};
    const nrlmsise00_output expected = series_model()->evaluate(series_model()->prepare(c), p);
    CHECK(got.density_with_anomalous_o == expected.density_with_anomalous_o);
    CHECK(got.o == expected.o);
    CHECK(got.temperature == expected.temperature);
  }
  CHECK(series.prepared_count() == 2);  // two UTC days
}

TEST_CASE("nrlmsise00_series: a provider's Ap history, prepared per 3-hour interval", "[atmosphere][nrlmsise00]") {
  const epoch start = epoch::from_calendar(2024, 6, 20, 0, 0, 0.0);
  const auto provider = std::make_shared<const constant_space_weather>(150.0, 140.0, 12.0);
  nrlmsise00_series_inputs in;
  in.provider = provider;
  in.provider_history = true;
  nrlmsise00_series series(series_model(), start, in);
  // Two points in 0h-3h, one in 3h-6h, one in 21h-24h: three intervals.
  for (double s : {600.0, 7000.0, 12000.0, 80000.0}) {
    const nrlmsise00_output got = series.at(s, 300e3, 10.0 * deg, 20.0 * deg, std::nan(""));
    nrlmsise00_conditions c = nrlmsise00_conditions_at(*provider, start + s);
    c.use_ap_history = true;
    nrlmsise00_switches sw;
    sw.sw[9] = -1;  // the history, as the reference selects it
    const nrlmsise00_output expected =
        series_model()->evaluate(series_model()->prepare(c, sw), {s, 300e3, 10.0 * deg, 20.0 * deg, std::nan("")});
    CHECK(got.density_with_anomalous_o == expected.density_with_anomalous_o);
  }
  CHECK(series.prepared_count() == 3);
}

TEST_CASE("nrlmsise00_series: checks its inputs", "[atmosphere][nrlmsise00]") {
  const epoch start = epoch::from_calendar(2024, 6, 20, 0, 0, 0.0);
  CHECK_THROWS_AS(nrlmsise00_series(nullptr, start, {}), invalid_input);
  nrlmsise00_series_inputs bad;
  bad.constant.f107 = 0.0;
  CHECK_THROWS_AS(nrlmsise00_series(series_model(), start, bad), invalid_input);
  nrlmsise00_series_inputs switches;
  switches.switches.sw[5] = 3;  // switches are 0, 1 or 2
  CHECK_THROWS_AS(nrlmsise00_series(series_model(), start, switches), invalid_input);
  switches.switches.sw[5] = 1;
  switches.switches.sw[9] = -1;  // the history switch without a history: the model's error at the first point
  nrlmsise00_series no_history(series_model(), start, switches);
  CHECK_THROWS_AS(no_history.at(0.0, 300e3, 0.0, 0.0, std::nan("")), invalid_input);
}
